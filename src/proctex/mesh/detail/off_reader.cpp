#include "proctex/mesh/detail/off_reader.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <limits>
#include <type_traits>
#include <vector>

#include "proctex/base/error.h"

namespace proctex::mesh::detail {
namespace {

// Lines with their numbers, comments and blank lines skipped, each split into tokens.
class Lines {
 public:
  explicit Lines(std::string_view text) : text_(text) {}

  // The next line that holds a token; false at the end of the file.
  bool next(std::vector<std::string_view>& tokens) {
    while (at_ < text_.size()) {
      const std::size_t end = std::min(text_.find('\n', at_), text_.size());
      std::string_view line = text_.substr(at_, end - at_);
      at_ = end + 1;
      ++number_;
      if (const std::size_t hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
      tokens.clear();
      std::size_t i = 0;
      while (i < line.size()) {
        while (i < line.size() && is_space(line[i])) ++i;
        const std::size_t start = i;
        while (i < line.size() && !is_space(line[i])) ++i;
        if (i > start) tokens.push_back(line.substr(start, i - start));
      }
      if (!tokens.empty()) return true;
    }
    return false;
  }
  int number() const { return number_; }

 private:
  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }
  std::string_view text_;
  std::size_t at_ = 0;
  int number_ = 0;
};

struct Variant {
  bool uv = false, color = false, normal = false;
};

// The keyword's prefixes, in Geomview's order: [ST][C][N][4][n]OFF.
bool parse_keyword(std::string_view word, Variant& variant, std::string& problem) {
  const std::size_t off = word.rfind("OFF");
  if (off == std::string_view::npos || off + 3 != word.size()) return false;
  std::string_view prefix = word.substr(0, off);
  if (prefix.starts_with("ST")) variant.uv = true, prefix.remove_prefix(2);
  if (prefix.starts_with("C")) variant.color = true, prefix.remove_prefix(1);
  if (prefix.starts_with("N")) variant.normal = true, prefix.remove_prefix(1);
  if (prefix.starts_with("4") || prefix.starts_with("n"))
    problem = "'" + std::string(word) + "' meshes are not 3D: proctex reads 3D OFF only";
  else if (!prefix.empty())
    return false;
  return true;
}

// A whole token as a number (a leading '+' allowed, as C's strtod allows it). A float beyond the
// range of floats reads as strtof reads it (infinity, or zero for a tiny one), so that a huge
// value is reported as not finite rather than as not a number.
template <class T>
bool parse_number(std::string_view token, T& value) {
  if (token.size() > 1 && token[0] == '+') token.remove_prefix(1);
  const char* end = token.data() + token.size();
  const auto [ptr, error] = std::from_chars(token.data(), end, value);
  if constexpr (std::is_floating_point_v<T>) {
    if (error == std::errc::result_out_of_range && ptr == end) {
      value = std::strtof(std::string(token).c_str(), nullptr);
      return true;
    }
  }
  return error == std::errc() && ptr == end;
}

}  // namespace

bool looks_like_off(std::string_view text) {
  Lines lines(text);
  std::vector<std::string_view> tokens;
  if (!lines.next(tokens)) return false;
  Variant variant;
  std::string problem;
  return parse_keyword(tokens[0], variant, problem);
}

MergedMesh read_off(std::string_view text, const std::string& name) {
  Lines lines(text);
  auto fail = [&](const std::string& what) { return UserError(name + ": line " + std::to_string(lines.number()) + ": " + what); };
  std::vector<std::string_view> tokens;
  if (!lines.next(tokens)) throw UserError(name + ": the file holds only comments");

  Variant variant;
  std::string problem;
  std::size_t first = 0;
  if (parse_keyword(tokens[0], variant, problem)) {
    if (!problem.empty()) throw fail(problem);
    if (tokens.size() > 1 && tokens[1] == "BINARY") throw fail("binary OFF is not supported: write it as text");
    first = 1;
  }
  // The counts may follow the keyword on its line or come on the next one.
  if (first == tokens.size()) {
    if (!lines.next(tokens)) throw fail("the file ends before the vertex and face counts");
    first = 0;
  }
  std::uint64_t vertex_count = 0, face_count = 0;
  if (tokens.size() - first < 2 || !parse_number(tokens[first], vertex_count) || !parse_number(tokens[first + 1], face_count))
    throw fail("expected the vertex and face counts ('VERTICES FACES EDGES'), found '" + std::string(tokens[first]) + "'");
  const int header_line = lines.number();
  // Each vertex takes at least 6 bytes ("0 0 0\n") and each face 8 ("3 0 1 2\n"): a header
  // promising more than the file can hold is rejected before anything is allocated.
  if (vertex_count > text.size() / 6 || face_count > text.size() / 8 || vertex_count >= std::numeric_limits<std::uint32_t>::max())
    throw fail("the header promises " + std::to_string(vertex_count) + " vertices and " + std::to_string(face_count) +
               " faces, more than a file of " + std::to_string(text.size()) + " bytes can hold");

  const std::size_t values = 3 + (variant.normal ? 3 : 0) + (variant.color ? 3 : 0) + (variant.uv ? 2 : 0);
  std::vector<Vec3f> positions, normals;
  std::vector<Vec4f> colors;
  std::vector<Vec2f> uv;
  positions.reserve(vertex_count);
  auto ends_early = [&](const char* what, std::uint64_t read, std::uint64_t promised) {
    return UserError(name + ": the file ends after " + std::to_string(read) + " of the " + std::to_string(promised) +
                     " " + what + " its header (line " + std::to_string(header_line) + ") promises");
  };
  for (std::uint64_t v = 0; v < vertex_count; ++v) {
    if (!lines.next(tokens)) throw ends_early("vertices", v, vertex_count);
    if (tokens.size() < values)
      throw fail("vertex " + std::to_string(v) + " has " + std::to_string(tokens.size()) + " values, " +
                 std::to_string(values) + " expected");
    float f[12] = {};
    for (std::size_t k = 0; k < values; ++k) {
      if (!parse_number(tokens[k], f[k])) throw fail("'" + std::string(tokens[k]) + "' is not a number");
      if (!std::isfinite(f[k])) throw fail("vertex " + std::to_string(v) + " has a value that is not finite");
    }
    std::size_t k = 0;
    positions.push_back(Vec3f{{f[0], f[1], f[2]}});
    k = 3;
    if (variant.normal) normals.push_back(Vec3f{{f[k], f[k + 1], f[k + 2]}}), k += 3;
    if (variant.color) {
      // A fourth colour value (alpha) is optional: present when the line is one longer.
      float alpha = 1.0f;
      const bool has_alpha = tokens.size() > values && parse_number(tokens[values], alpha) && std::isfinite(alpha);
      Vec4f c{{f[k], f[k + 1], f[k + 2], has_alpha ? alpha : 1.0f}};
      // Integers above 1 are 0..255 colours.
      if (c[0] > 1.0f || c[1] > 1.0f || c[2] > 1.0f || c[3] > 1.0f)
        for (int j = 0; j < 4; ++j) c[j] /= 255.0f;
      colors.push_back(c);
      k += 3;
    }
    if (variant.uv) uv.push_back(Vec2f{{f[k], f[k + 1]}});
  }

  MergedMesh merged;
  TriangleMesh& out = merged.mesh;
  std::vector<std::uint32_t> output_index(positions.size(), std::numeric_limits<std::uint32_t>::max());
  auto output_vertex = [&](std::uint32_t v) {
    if (output_index[v] != std::numeric_limits<std::uint32_t>::max()) return output_index[v];
    output_index[v] = static_cast<std::uint32_t>(out.positions.size());
    out.positions.push_back(positions[v]);
    Vec3f n{};
    bool usable = false;
    if (variant.normal) {
      const float len = std::sqrt(normals[v][0] * normals[v][0] + normals[v][1] * normals[v][1] + normals[v][2] * normals[v][2]);
      usable = std::isfinite(len) && len > 0.0f;
      if (usable) n = Vec3f{{normals[v][0] / len, normals[v][1] / len, normals[v][2] / len}};
    }
    out.normals.push_back(n);
    merged.has_normal.push_back(usable ? 1 : 0);
    out.uv.push_back(variant.uv ? uv[v] : Vec2f{});
    out.colors.push_back(variant.color ? colors[v] : Vec4f{{1, 1, 1, 1}});
    return output_index[v];
  };
  std::vector<std::uint32_t> polygon;
  for (std::uint64_t f = 0; f < face_count; ++f) {
    if (!lines.next(tokens)) throw ends_early("faces", f, face_count);
    std::uint64_t corners = 0;
    if (!parse_number(tokens[0], corners)) throw fail("expected a face's vertex count, found '" + std::string(tokens[0]) + "'");
    if (corners > tokens.size() - 1)
      throw fail("the face has " + std::to_string(corners) + " vertices, the line lists " + std::to_string(tokens.size() - 1));
    polygon.clear();
    for (std::size_t k = 1; k <= corners; ++k) {
      std::uint64_t index = 0;
      if (!parse_number(tokens[k], index)) throw fail("'" + std::string(tokens[k]) + "' is not a vertex index");
      if (index >= vertex_count)
        throw fail("vertex index " + std::to_string(index) + " is out of range (the file has " +
                   std::to_string(vertex_count) + " vertices)");
      polygon.push_back(static_cast<std::uint32_t>(index));
    }
    // The rest of the line is the face's colour, which proctex does not use.
    for (std::size_t k = 2; k < polygon.size(); ++k)
      out.triangles.push_back({output_vertex(polygon[0]), output_vertex(polygon[k - 1]), output_vertex(polygon[k])});
  }
  merged.any_uv = variant.uv;
  merged.any_color = variant.color;
  return merged;
}

}  // namespace proctex::mesh::detail
