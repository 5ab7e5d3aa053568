#include "proctex/base/diagnostic.h"

namespace proctex {

namespace {

std::string_view severity_name(Severity severity) {
  switch (severity) {
    case Severity::Error: return "error";
    case Severity::Warning: return "warning";
    case Severity::Note: return "note";
  }
  return "error";
}

// The text of 1-based line `line`, without its newline; empty when there is no such line.
std::string_view source_line(std::string_view source, std::uint32_t line) {
  std::size_t start = 0;
  for (std::uint32_t i = 1; i < line; ++i) {
    const std::size_t next = source.find('\n', start);
    if (next == std::string_view::npos) return {};
    start = next + 1;
  }
  std::size_t end = source.find('\n', start);
  if (end == std::string_view::npos) end = source.size();
  std::string_view text = source.substr(start, end - start);
  if (!text.empty() && text.back() == '\r') text.remove_suffix(1);
  return text;
}

}  // namespace

std::string format_diagnostic(const Diagnostic& diagnostic, std::string_view file_name,
                              std::string_view source) {
  std::string out(file_name);
  if (diagnostic.loc.line > 0) {
    out += ':' + std::to_string(diagnostic.loc.line);
    if (diagnostic.loc.column > 0) out += ':' + std::to_string(diagnostic.loc.column);
  }
  out += ": ";
  out += severity_name(diagnostic.severity);
  out += ": ";
  out += diagnostic.message;
  out += '\n';
  const std::string_view line = source_line(source, diagnostic.loc.line);
  if (diagnostic.loc.line > 0 && !line.empty()) {
    out += "    ";
    out += line;
    out += '\n';
    if (diagnostic.loc.column > 0) {
      out += "    ";
      // Keep tabs so that the caret lines up under tab-indented source.
      for (std::uint32_t i = 1; i < diagnostic.loc.column && i - 1 < line.size(); ++i)
        out += line[i - 1] == '\t' ? '\t' : ' ';
      out += "^\n";
    }
  }
  return out;
}

std::string format_diagnostics(const std::vector<Diagnostic>& diagnostics,
                               std::string_view file_name, std::string_view source) {
  std::string out;
  for (const Diagnostic& diagnostic : diagnostics)
    out += format_diagnostic(diagnostic, file_name, source);
  return out;
}

bool has_errors(const std::vector<Diagnostic>& diagnostics) {
  for (const Diagnostic& diagnostic : diagnostics)
    if (diagnostic.severity == Severity::Error) return true;
  return false;
}

}  // namespace proctex
