#include "proctex/mesh/detail/ply_header_check.h"

#include <charconv>
#include <cstdint>
#include <vector>

#include "proctex/base/error.h"

namespace proctex::mesh::detail {
namespace {

// Bytes of one value of a PLY scalar type in a binary file; 0 for an unknown type.
std::size_t type_size(std::string_view t) {
  if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
  if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
  if (t == "int" || t == "uint" || t == "float" || t == "int32" || t == "uint32" || t == "float32") return 4;
  if (t == "double" || t == "float64") return 8;
  return 0;
}

std::vector<std::string_view> words_of(std::string_view line) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
    if (i > start) words.push_back(line.substr(start, i - start));
  }
  return words;
}

}  // namespace

bool looks_like_ply(std::string_view start) {
  return start.starts_with("ply\n") || start.starts_with("ply\r\n");
}

void check_ply_header(std::string_view bytes, std::uint64_t file_size, const std::string& name) {
  int number = 0;
  auto fail = [&](const std::string& what) { return UserError(name + ": line " + std::to_string(number) + ": " + what); };
  std::size_t at = 0;
  bool binary = false, ended = false, any_element = false;
  std::uint64_t least_bytes = 0;   // what the elements need at the least
  std::uint64_t element_count = 0, element_bytes = 0;
  auto close_element = [&] {  // saturating: a count of 2^63 needs more than any file has
    const std::uint64_t limit = UINT64_MAX / 2;
    const std::uint64_t need = element_bytes == 0 ? 0 : element_count > limit / element_bytes ? limit : element_count * element_bytes;
    least_bytes = least_bytes > limit - need ? limit : least_bytes + need;
  };
  while (at < bytes.size() && !ended) {
    const std::size_t end = bytes.find('\n', at);
    if (end == std::string_view::npos) break;
    std::string_view line = bytes.substr(at, end - at);
    at = end + 1;
    ++number;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    const std::vector<std::string_view> w = words_of(line);
    if (number == 1) {
      if (line != "ply") throw fail("not a PLY file (it must start with 'ply')");
      continue;
    }
    if (w.empty()) throw fail("an empty header line");
    if (w[0] == "comment" || w[0] == "obj_info") continue;
    if (w[0] == "format") {
      if (w.size() != 3 || (w[1] != "ascii" && w[1] != "binary_little_endian" && w[1] != "binary_big_endian") || w[2] != "1.0")
        throw fail("expected 'format ascii|binary_little_endian|binary_big_endian 1.0', found '" + std::string(line) + "'");
      binary = w[1] != "ascii";
    } else if (w[0] == "element") {
      std::uint64_t count = 0;
      if (w.size() != 3 || std::from_chars(w[2].data(), w[2].data() + w[2].size(), count).ptr != w[2].data() + w[2].size())
        throw fail("expected 'element NAME COUNT', found '" + std::string(line) + "'");
      close_element();
      element_count = count, element_bytes = 0, any_element = true;
    } else if (w[0] == "property") {
      if (!any_element) throw fail("a property before any element");
      const bool list = w.size() == 5 && w[1] == "list";
      if (list ? (type_size(w[2]) == 0 || type_size(w[3]) == 0) : (w.size() != 3 || type_size(w[1]) == 0))
        throw fail("expected 'property TYPE NAME' or 'property list COUNT_TYPE TYPE NAME' with PLY's types, found '" +
                   std::string(line) + "'");
      // A value takes its size in a binary file and at least two bytes ("0 ") in a text one; a
      // list takes at least its count.
      element_bytes += binary ? type_size(w[list ? 2 : 1]) : 2;
    } else if (w[0] == "end_header") {
      if (w.size() != 1) throw fail("expected 'end_header', found '" + std::string(line) + "'");
      ended = true;
    } else {
      throw fail("unexpected header line '" + std::string(line) + "'");
    }
  }
  if (!ended) throw UserError(name + ": the PLY header has no end_header line");
  close_element();
  const std::uint64_t body = file_size > at ? file_size - at : 0;
  if (least_bytes > body)
    throw UserError(name + ": the PLY header's elements need at least " + std::to_string(least_bytes) +
                    " bytes, the file has " + std::to_string(body) + " after its header");
}

}  // namespace proctex::mesh::detail
