#include "proctex/texture/probe.h"

#include <cctype>
#include <string_view>
#include <vector>

#include "proctex/base/error.h"

namespace proctex::texture {

namespace {

// Declared before the user's source: where the value goes, and how each type becomes four
// components and a count.
constexpr std::string_view kPrefix =
    "vec4 ptl_probe_value = vec4(0.0); float ptl_probe_count = 0.0; "
    "void ptl_show(float x) { ptl_probe_value = vec4(x, 0.0, 0.0, 0.0); ptl_probe_count = 1.0; } "
    "void ptl_show(vec2 x) { ptl_probe_value = vec4(x, 0.0, 0.0); ptl_probe_count = 2.0; } "
    "void ptl_show(vec3 x) { ptl_probe_value = vec4(x, 0.0); ptl_probe_count = 3.0; } "
    "void ptl_show(vec4 x) { ptl_probe_value = x; ptl_probe_count = 4.0; } "
    "void ptl_show(int x) { ptl_show(float(x)); } void ptl_show(ivec2 x) { ptl_show(vec2(x)); } "
    "void ptl_show(ivec3 x) { ptl_show(vec3(x)); } void ptl_show(ivec4 x) { ptl_show(vec4(x)); } "
    "void ptl_show(bool x) { ptl_show(x ? 1.0 : 0.0); } ";

// The user's main, renamed in place to a name of the same length (so no column moves).
constexpr std::string_view kUserMain = "ptlm";

// After the source: the outputs, and the main that runs the user's and hands the value out.
constexpr std::string_view kSuffix = R"(
out float ptl_probe0;
out float ptl_probe1;
out float ptl_probe2;
out float ptl_probe3;
out float ptl_probe_n;
void main() {
  ptlm();
  ptl_probe0 = ptl_probe_value.x;
  ptl_probe1 = ptl_probe_value.y;
  ptl_probe2 = ptl_probe_value.z;
  ptl_probe3 = ptl_probe_value.w;
  ptl_probe_n = ptl_probe_count;
}
)";

// Offsets of the source's code: comments are blanked out (same length, newlines kept), so that
// searches for braces and names do not see them.
std::string without_comments(const std::string& s) {
  std::string out = s;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.compare(i, 2, "//") == 0) {
      while (i < s.size() && s[i] != '\n') out[i++] = ' ';
    } else if (s.compare(i, 2, "/*") == 0) {
      const std::size_t end = s.find("*/", i + 2);
      const std::size_t stop = end == std::string::npos ? s.size() : end + 2;
      for (; i < stop; ++i)
        if (s[i] != '\n') out[i] = ' ';
      --i;
    }
  }
  return out;
}

bool is_identifier_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

struct MainBody {
  std::size_t name = std::string::npos, close = std::string::npos;  // offsets of `main` and its `}`
};

// Where `NAME(...) { ... }` is defined, or npos offsets.
MainBody find_function(const std::string& code, std::string_view name) {
  const std::size_t n = name.size();
  for (std::size_t at = code.find(name); at != std::string::npos; at = code.find(name, at + n)) {
    if (at > 0 && is_identifier_char(code[at - 1])) continue;
    if (at + n < code.size() && is_identifier_char(code[at + n])) continue;
    std::size_t i = at + n;
    while (i < code.size() && std::isspace(static_cast<unsigned char>(code[i]))) ++i;
    if (i >= code.size() || code[i] != '(') continue;
    const std::size_t close = code.find(')', i);
    if (close == std::string::npos) return {};
    i = close + 1;
    while (i < code.size() && std::isspace(static_cast<unsigned char>(code[i]))) ++i;
    if (i >= code.size() || code[i] != '{') continue;  // a declaration, not the body
    int depth = 0;
    for (; i < code.size(); ++i) {
      if (code[i] == '{') ++depth;
      if (code[i] == '}' && --depth == 0) return {at, i};
    }
    return {};
  }
  return {};
}

// The offset of the first code at global scope outside preprocessor conditionals (where the
// prefix goes, so that every function of the texture can call it): the start of the first line
// that is neither blank nor a directive, at #if depth 0.
std::size_t first_code(const std::string& code) {
  int depth = 0;
  for (std::size_t line = 0; line < code.size();) {
    std::size_t end = code.find('\n', line);
    if (end == std::string::npos) end = code.size();
    const std::size_t first = code.find_first_not_of(" \t\r", line);
    if (first < end) {
      if (code[first] == '#') {
        const std::size_t word = code.find_first_not_of(" \t", first + 1);
        if (word < end && code.compare(word, 2, "if") == 0) ++depth;
        if (word < end && code.compare(word, 5, "endif") == 0) --depth;
      } else if (depth == 0) {
        return first;
      }
    }
    line = end + 1;
  }
  return code.size();
}

// The brace depth at `offset`: 0 at global scope.
int depth_at(const std::string& code, std::size_t offset) {
  int depth = 0;
  for (std::size_t i = 0; i < offset && i < code.size(); ++i) depth += code[i] == '{' ? 1 : code[i] == '}' ? -1 : 0;
  return depth;
}

std::string rewritten(const std::string& source, const ProbeRequest& request, const std::string& suffix);

}  // namespace

ProbeRequest parse_probe(const std::string& text) {
  ProbeRequest request;
  request.expression = text;
  if (const std::size_t at = text.rfind('@'); at != std::string::npos) {
    const std::string digits = text.substr(at + 1);
    if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 7)
      throw UserError("--show " + text + ": expected EXPRESSION or EXPRESSION@LINE, LINE a line number");
    request.line = std::stoi(digits);
    request.expression = text.substr(0, at);
    if (*request.line < 1) throw UserError("--show " + text + ": lines are counted from 1");
  }
  if (request.expression.find_first_not_of(" \t") == std::string::npos)
    throw UserError("--show " + text + ": give the name of a variable or an expression to show");
  if (request.expression.find_first_of(";{}\n") != std::string::npos)
    throw UserError("--show " + text + ": an expression, not statements");
  return request;
}

std::string probe_source(const std::string& source, const ProbeRequest& request) {
  return rewritten(source, request, std::string(kSuffix));
}

std::string probe_colour_source(const std::string& source, const ProbeRequest& request, const std::string& colour_output,
                                int colour_components) {
  return probe_rgb_source(source, request, colour_output, colour_components,
                          "(ptl_probe_count == 1.0 ? vec3(ptl_probe_value.x) : ptl_probe_value.xyz)");
}

std::string probe_rgb_source(const std::string& source, const ProbeRequest& request, const std::string& colour_output,
                             int colour_components, const std::string& rgb) {
  return rewritten(source, request,
                   "\nvoid main() {\n  ptlm();\n  " + colour_output + " = " +
                       (colour_components == 4 ? "vec4(" + rgb + ", 1.0)" : rgb) + ";\n}\n");
}

namespace {

std::string rewritten(const std::string& source, const ProbeRequest& request, const std::string& suffix) {
  const std::string code = without_comments(source);
  // A Shadertoy shader's mainImage is kept (the compiler declares its uniforms for it), and the
  // main after it runs it as Shadertoy does.
  MainBody main = find_function(code, "main");
  const bool shadertoy = main.close == std::string::npos;
  if (shadertoy) main = find_function(code, "mainImage");
  if (main.close == std::string::npos)
    throw UserError("--show: the texture has no `void main() { ... }` or Shadertoy `void mainImage(...) { ... }` to show a "
                    "value of");
  const std::string shown = "--show " + request.expression + (request.line ? "@" + std::to_string(*request.line) : "");
  std::size_t capture_at = main.close;
  if (request.line) {
    // The end of the line's code (before a // comment), so that the capture follows its statement.
    std::size_t begin = 0;
    for (int l = 1; l < *request.line; ++l) {
      begin = code.find('\n', begin);
      if (begin == std::string::npos)
        throw UserError(shown + ": the texture has only " + std::to_string(l) + " lines");
      ++begin;
    }
    std::size_t end = code.find('\n', begin);
    if (end == std::string::npos) end = code.size();
    while (end > begin && std::isspace(static_cast<unsigned char>(code[end - 1]))) --end;
    if (end == begin) throw UserError(shown + ": line " + std::to_string(*request.line) + " has no code");
    if (depth_at(code, end) == 0 && code[end - 1] != '}')
      throw UserError(shown + ": line " + std::to_string(*request.line) + " is not inside a function");
    capture_at = end;
  }
  const std::size_t prefix_at = first_code(code);
  if (prefix_at > main.name || capture_at < prefix_at) throw UserError(shown + ": cannot find where the texture's code starts");
  // The rename keeps every length; the insertions go latest offset first.
  std::string out = source;
  if (!shadertoy) out.replace(main.name, kUserMain.size(), kUserMain);
  out.insert(capture_at, " ptl_show(" + request.expression + "); ");
  out.insert(prefix_at, kPrefix);
  std::string after = suffix;
  if (shadertoy) after.replace(after.find("ptlm();"), 7, "mainImage(gl_FragColor, gl_FragCoord.xy);");
  out += after;
  return out;
}

}  // namespace

}  // namespace proctex::texture
