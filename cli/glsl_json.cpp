#include "cli/glsl_json.h"

#include <cctype>
#include <cstdlib>
#include <regex>
#include <string_view>

#include "proctex/ir/conventions.h"
#include "proctex/texture/texture.h"

namespace proctex::cli {

namespace {

std::string_view line_of(const std::string& source, std::uint32_t line) {
  std::size_t begin = 0;
  for (std::uint32_t l = 1; l < line && begin != std::string::npos; ++l) {
    begin = source.find('\n', begin);
    if (begin != std::string::npos) ++begin;
  }
  if (begin == std::string::npos || begin > source.size()) return {};
  const std::size_t end = source.find('\n', begin);
  return std::string_view(source).substr(begin, end == std::string::npos ? std::string::npos : end - begin);
}

// The diagnostic's column through the end of the word (identifier or number) that starts there,
// at least one character, so that an editor can underline it.
std::uint32_t end_column(const std::string& source, SourceLoc loc) {
  const std::string_view text = line_of(source, loc.line);
  std::size_t c = loc.column ? loc.column - 1 : 0;
  const std::size_t start = c;
  auto word = [](char ch) { return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_'; };
  while (c < text.size() && word(text[c])) ++c;
  if (c == start) ++c;
  return static_cast<std::uint32_t>(c + 1);
}

nlohmann::json diagnostic_json(const std::string& source, const Diagnostic& d) {
  const char* severity = d.severity == Severity::Error ? "error"
                         : d.severity == Severity::Warning ? "warning" : "note";
  return {{"line", d.loc.line}, {"column", d.loc.column}, {"end_column", end_column(source, d.loc)},
          {"severity", severity}, {"message", d.message}};
}

nlohmann::json component_json(ir::Type type, std::uint32_t bits) {
  switch (type) {
    case ir::Type::Float: return ir::bits_float(bits);
    case ir::Type::Int: return static_cast<std::int32_t>(bits);
    case ir::Type::Bool: return bits != 0;
  }
  return nullptr;
}

nlohmann::json uniform_json(const ir::Program& program, const ir::Parameter& param,
                            const std::string& source) {
  nlohmann::json value = nlohmann::json::array();
  for (std::size_t i = 0; i < param.regs.size(); ++i)
    value.push_back(component_json(program.regs[param.regs[i]].type, param.defaults[i]));
  nlohmann::json u = {{"name", param.name}, {"type", param.type},
                      {"default", value.size() == 1 ? value[0] : value}};
  // A tool's uniform (u_time, iResolution, ...) declared without a value: the page sets it from
  // the frame, as the tool would, and shows no control for it.
  if (ir::bound_convention(param)) u["convention"] = true;
  static const std::regex range(R"(//\s*range\s+([-+]?[0-9.eE+-]+)\s*\.\.\s*([-+]?[0-9.eE+-]+))");
  const std::string line(line_of(source, param.loc.line));
  std::smatch m;
  if (std::regex_search(line, m, range)) {
    char* end1 = nullptr;
    char* end2 = nullptr;
    const std::string a = m[1], b = m[2];
    const double lo = std::strtod(a.c_str(), &end1), hi = std::strtod(b.c_str(), &end2);
    if (*end1 == '\0' && *end2 == '\0' && lo < hi) u["range"] = {lo, hi};
  }
  return u;
}

}  // namespace

nlohmann::json compile_to_json(const std::string& source, const std::string& name,
                               const glsl::EmitOptions& options) {
  nlohmann::json out = {{"glsl", nullptr}, {"diagnostics", nlohmann::json::array()},
                        {"uniforms", nlohmann::json::array()}, {"varyings", nlohmann::json::array()},
                        {"reads_time", false}, {"textures", nlohmann::json::array()}};
  const texture::CompileResult compiled = texture::Texture::compile(source, name);
  for (const Diagnostic& d : compiled.diagnostics) out["diagnostics"].push_back(diagnostic_json(source, d));
  if (!compiled.texture) return out;
  const ir::Program& program = compiled.texture->program();
  try {
    const glsl::Shader shader = glsl::emit(program, options);
    out["glsl"] = shader.source;
    out["varyings"] = shader.varyings;
    out["reads_time"] = shader.reads_time;
    out["textures"] = shader.textures;
  } catch (const glsl::GlslError& e) {
    out["diagnostics"].push_back(diagnostic_json(source, Diagnostic{Severity::Error, e.loc(), e.what()}));
    return out;
  } catch (const UserError& e) {
    out["diagnostics"].push_back(diagnostic_json(source, Diagnostic{Severity::Error, {}, e.what()}));
    return out;
  }
  for (const ir::Parameter& param : program.params) out["uniforms"].push_back(uniform_json(program, param, source));
  return out;
}

}  // namespace proctex::cli
