#pragma once
// A synthesis result as coordinates: for every output pixel, the exemplar pixel it shows. Both
// methods work on coordinates, so the colours, any companion map of the exemplar (roughness,
// height) and the score's copy detection all come from the same map.
#include <cstdint>
#include <filesystem>
#include <vector>

#include "proctex/image/image.h"

namespace proctex::synth {

// An exemplar pixel; exemplars are at most 65535 pixels across.
struct Coord {
  std::uint16_t x = 0, y = 0;
  friend bool operator==(Coord a, Coord b) { return a.x == b.x && a.y == b.y; }
};

struct CoordMap {
  int width = 0, height = 0;
  std::vector<Coord> coords;  // row-major, row 0 at the top

  CoordMap() = default;
  CoordMap(int w, int h) : width(w), height(h), coords(static_cast<std::size_t>(w) * static_cast<std::size_t>(h)) {}
  Coord& at(int x, int y) { return coords[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)]; }
  Coord at(int x, int y) const { return coords[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)]; }
};

// The output image: each pixel copies its exemplar pixel (all channels). The map's coordinates
// must lie inside `source`.
image::Image apply_coords(const CoordMap& map, const image::Image& source);

// Two float channels (x, y) in exemplar pixels, for --coords FILE (.exr or .npy).
image::Image coords_image(const CoordMap& map);

// The inverse of coords_image, for `synth-score --coords`: rounds each pixel to the nearest
// exemplar pixel; a coordinate outside exemplar_width x exemplar_height is a UserError naming
// the file and the pixel.
CoordMap coords_from_image(const image::Image& image, int exemplar_width, int exemplar_height,
                           const std::filesystem::path& path);

}  // namespace proctex::synth
