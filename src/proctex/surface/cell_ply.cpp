#include "proctex/surface/cell_ply.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "proctex/base/atomic_file.h"
#include "proctex/base/error.h"

namespace proctex::surface {
namespace {

template <class T>
void put(std::string& out, T value) {
  static_assert(std::endian::native == std::endian::little, "PLY output assumes a little-endian host");
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  out.append(bytes, sizeof(T));
}

}  // namespace

void write_cells_ply(const std::filesystem::path& path, const CellGraph& graph,
                     const std::vector<NamedValues>& fields, const std::vector<float>& edge_weights,
                     const std::vector<std::uint8_t>& rgb) {
  std::size_t pairs = 0;
  for (std::uint32_t i = 0; i < graph.size(); ++i)
    for (std::uint32_t k = graph.offsets[i]; k < graph.offsets[i + 1]; ++k) pairs += graph.neighbours[k] > i;
  std::ostringstream header;
  header << "ply\nformat binary_little_endian 1.0\ncomment proctex surface cells\n"
         << "element vertex " << graph.size() << "\n"
         << "property float x\nproperty float y\nproperty float z\n"
         << "property float nx\nproperty float ny\nproperty float nz\n";
  for (const NamedValues& f : fields) header << "property float " << f.name << "\n";
  if (!rgb.empty()) header << "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  header << "property float area\n"
         << "element edge " << pairs << "\n"
         << "property int vertex1\nproperty int vertex2\nproperty float weight\nend_header\n";
  std::string body = header.str();
  body.reserve(body.size() + graph.size() * (28 + 4 * fields.size()) + pairs * 12);
  for (std::size_t i = 0; i < graph.size(); ++i) {
    for (int c = 0; c < 3; ++c) put(body, graph.sites[i].position[c]);
    for (int c = 0; c < 3; ++c) put(body, graph.normals[i][c]);
    for (const NamedValues& f : fields) put(body, (*f.values)[i]);
    if (!rgb.empty()) body.append(reinterpret_cast<const char*>(&rgb[3 * i]), 3);
    put(body, graph.areas[i]);
  }
  for (std::uint32_t i = 0; i < graph.size(); ++i)
    for (std::uint32_t k = graph.offsets[i]; k < graph.offsets[i + 1]; ++k) {
      if (graph.neighbours[k] <= i) continue;
      put(body, static_cast<std::int32_t>(i));
      put(body, static_cast<std::int32_t>(graph.neighbours[k]));
      put(body, edge_weights.empty() ? 0.0f : edge_weights[k]);
    }
  write_file_atomically(path, [&](const std::filesystem::path& temp) {
    std::ofstream file(temp, std::ios::binary);
    file.write(body.data(), static_cast<std::streamsize>(body.size()));
    if (!file) throw UserError(path.string() + ": cannot write the file");
  });
}

namespace {

enum class Format { Ascii, Little, Big };

struct Property {
  std::string name, type;
  bool list = false;
  std::string count_type;
};

struct Element {
  std::string name;
  std::size_t count = 0;
  std::vector<Property> properties;
};

std::size_t type_size(const std::string& t) {
  if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
  if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
  if (t == "int" || t == "uint" || t == "float" || t == "int32" || t == "uint32" || t == "float32") return 4;
  if (t == "double" || t == "float64") return 8;
  return 0;
}

// What a value of an unsigned integer type at its maximum stands for 1 (PLY's 8-bit colours).
float unsigned_full_scale(const std::string& t) {
  if (t == "uchar" || t == "uint8") return 255.0f;
  if (t == "ushort" || t == "uint16") return 65535.0f;
  return 1.0f;
}

double decode(const char* p, const std::string& t, Format f) {
  char b[8];
  const std::size_t n = type_size(t);
  std::memcpy(b, p, n);
  if (f == Format::Big) std::reverse(b, b + n);
  auto as = [&](auto v) {
    std::memcpy(&v, b, sizeof v);
    return static_cast<double>(v);
  };
  if (t == "char" || t == "int8") return as(std::int8_t{});
  if (t == "uchar" || t == "uint8") return as(std::uint8_t{});
  if (t == "short" || t == "int16") return as(std::int16_t{});
  if (t == "ushort" || t == "uint16") return as(std::uint16_t{});
  if (t == "int" || t == "int32") return as(std::int32_t{});
  if (t == "uint" || t == "uint32") return as(std::uint32_t{});
  if (t == "float" || t == "float32") return as(float{});
  return as(double{});
}

}  // namespace

int PlyVertices::find(const std::string& name) const {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<int>(i);
  return -1;
}

PlyVertices read_ply_vertices(const std::filesystem::path& path) {
  const std::string file_name = path.string();
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UserError(file_name + ": cannot open the file");
  auto fail = [&](int line, const std::string& what) -> void {
    throw UserError(file_name + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " + what);
  };
  std::string line;
  int number = 0;
  if (!std::getline(in, line) || (line != "ply" && line != "ply\r")) fail(1, "not a PLY file (it must start with 'ply')");
  ++number;
  Format format = Format::Ascii;
  std::vector<Element> elements;
  bool ended = false;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::string word;
    words >> word;
    if (word == "format") {
      std::string kind;
      words >> kind;
      if (kind == "ascii") format = Format::Ascii;
      else if (kind == "binary_little_endian") format = Format::Little;
      else if (kind == "binary_big_endian") format = Format::Big;
      else fail(number, "unknown format '" + kind + "'");
    } else if (word == "element") {
      Element e;
      long long count = -1;
      words >> e.name >> count;
      if (count < 0 || count > (1ll << 31)) fail(number, "element " + e.name + " has an impossible count");
      e.count = static_cast<std::size_t>(count);
      elements.push_back(e);
    } else if (word == "property") {
      if (elements.empty()) fail(number, "a property before any element");
      Property p;
      words >> p.type;
      if (p.type == "list") {
        p.list = true;
        words >> p.count_type >> p.type;
        if (type_size(p.count_type) == 0) fail(number, "unknown list count type '" + p.count_type + "'");
      }
      words >> p.name;
      if (type_size(p.type) == 0) fail(number, "unknown property type '" + p.type + "'");
      elements.back().properties.push_back(p);
    } else if (word == "end_header") {
      ended = true;
      break;
    } else if (word != "comment" && word != "obj_info" && !word.empty()) {
      fail(number, "unexpected header line '" + line + "'");
    }
  }
  if (!ended) fail(0, "the header has no end_header");

  PlyVertices out;
  std::size_t edge_pairs = 0;
  double edge_distance = 0.0;
  for (const Element& e : elements) {
    const bool vertices = e.name == "vertex", edges = e.name == "edge";
    int px = -1, py = -1, pz = -1, nx = -1, ny = -1, nz = -1, v1 = -1, v2 = -1;
    std::vector<int> value_index(e.properties.size(), -1);
    for (std::size_t k = 0; k < e.properties.size(); ++k) {
      const Property& p = e.properties[k];
      const int i = static_cast<int>(k);
      if (vertices && p.list) fail(0, "vertex property '" + p.name + "' is a list; vertices need plain numbers");
      if (p.name == "x") px = i;
      else if (p.name == "y") py = i;
      else if (p.name == "z") pz = i;
      else if (p.name == "nx") nx = i;
      else if (p.name == "ny") ny = i;
      else if (p.name == "nz") nz = i;
      else if (p.name == "vertex1") v1 = i;
      else if (p.name == "vertex2") v2 = i;
      else if (vertices) {
        value_index[k] = static_cast<int>(out.names.size());
        out.names.push_back(p.name);
        out.values.emplace_back(e.count);
        out.full_scale.push_back(unsigned_full_scale(p.type));
      }
    }
    if (vertices) {
      if (px < 0 || py < 0 || pz < 0) fail(0, "the vertices have no x, y and z");
      out.positions.resize(e.count);
      if (nx >= 0 && ny >= 0 && nz >= 0) out.normals.resize(e.count);
    }
    std::vector<double> row(e.properties.size());
    for (std::size_t r = 0; r < e.count; ++r) {
      for (std::size_t k = 0; k < e.properties.size(); ++k) {
        const Property& p = e.properties[k];
        std::size_t items = 1;
        if (p.list) {
          if (format == Format::Ascii) {
            double c = -1;
            if (!(in >> c) || c < 0) fail(0, "element " + e.name + " " + std::to_string(r) + " is cut short");
            items = static_cast<std::size_t>(c);
          } else {
            char b[8];
            if (!in.read(b, static_cast<std::streamsize>(type_size(p.count_type))))
              fail(0, "the file is cut short in element " + e.name + " " + std::to_string(r));
            items = static_cast<std::size_t>(decode(b, p.count_type, format));
          }
        }
        for (std::size_t item = 0; item < items; ++item) {
          double value = 0.0;
          if (format == Format::Ascii) {
            if (!(in >> value)) fail(0, "element " + e.name + " " + std::to_string(r) + " is cut short or not a number");
          } else {
            char b[8];
            if (!in.read(b, static_cast<std::streamsize>(type_size(p.type))))
              fail(0, "the file is cut short in element " + e.name + " " + std::to_string(r) + " (it declares " +
                          std::to_string(e.count) + ")");
            value = decode(b, p.type, format);
          }
          if (!p.list) row[k] = value;
        }
      }
      if (vertices) {
        const Vec3f pos{{static_cast<float>(row[static_cast<std::size_t>(px)]), static_cast<float>(row[static_cast<std::size_t>(py)]),
                         static_cast<float>(row[static_cast<std::size_t>(pz)])}};
        if (!std::isfinite(pos[0]) || !std::isfinite(pos[1]) || !std::isfinite(pos[2]))
          fail(0, "vertex " + std::to_string(r) + " has a position that is not a finite number");
        out.positions[r] = pos;
        if (!out.normals.empty())
          out.normals[r] = Vec3f{{static_cast<float>(row[static_cast<std::size_t>(nx)]), static_cast<float>(row[static_cast<std::size_t>(ny)]),
                                  static_cast<float>(row[static_cast<std::size_t>(nz)])}};
        for (std::size_t k = 0; k < row.size(); ++k)
          if (value_index[k] >= 0) out.values[static_cast<std::size_t>(value_index[k])][r] = static_cast<float>(row[k]);
      } else if (edges && v1 >= 0 && v2 >= 0) {
        const double a = row[static_cast<std::size_t>(v1)], b = row[static_cast<std::size_t>(v2)];
        if (a >= 0 && b >= 0 && a < static_cast<double>(out.positions.size()) && b < static_cast<double>(out.positions.size())) {
          edge_distance += static_cast<double>(length(out.positions[static_cast<std::size_t>(a)] - out.positions[static_cast<std::size_t>(b)]));
          ++edge_pairs;
        }
      }
    }
  }
  if (out.positions.empty()) fail(0, "the file has no vertices");
  const int area = out.find("area");
  if (area >= 0) {
    double mean = 0.0;
    for (float a : out.values[static_cast<std::size_t>(area)]) mean += a;
    mean /= static_cast<double>(out.positions.size());
    out.spacing = static_cast<float>(std::sqrt(std::max(mean, 0.0)));
  } else if (edge_pairs > 0) {
    // Relaxed cells' neighbours are ~1.07 spacings apart (hexagonal packing).
    out.spacing = static_cast<float>(edge_distance / static_cast<double>(edge_pairs) / 1.07);
  }
  if (!(out.spacing > 0.0f)) {
    Vec3f lo = out.positions[0], hi = lo;
    for (const Vec3f& p : out.positions)
      for (int c = 0; c < 3; ++c) lo[c] = std::min(lo[c], p[c]), hi[c] = std::max(hi[c], p[c]);
    // As if the points covered the faces of their box evenly.
    const Vec3f d = hi - lo;
    const double area_box = 2.0 * (d[0] * d[1] + d[1] * d[2] + d[0] * d[2]);
    out.spacing = static_cast<float>(std::sqrt(std::max(area_box, 1e-30) / static_cast<double>(out.positions.size())));
  }
  return out;
}

}  // namespace proctex::surface
