#include "proctex/synth/coord_map.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "proctex/base/error.h"

namespace proctex::synth {

image::Image apply_coords(const CoordMap& map, const image::Image& source) {
  image::Image out(map.width, map.height, source.channels);
  const std::size_t c = static_cast<std::size_t>(source.channels);
  for (std::size_t i = 0; i < map.coords.size(); ++i) {
    const Coord s = map.coords[i];
    const float* from = &source.pixels[source.index(s.x, s.y, 0)];
    std::copy(from, from + c, &out.pixels[i * c]);
  }
  return out;
}

image::Image coords_image(const CoordMap& map) {
  image::Image out(map.width, map.height, 2);
  for (std::size_t i = 0; i < map.coords.size(); ++i) {
    out.pixels[2 * i] = map.coords[i].x;
    out.pixels[2 * i + 1] = map.coords[i].y;
  }
  return out;
}

CoordMap coords_from_image(const image::Image& image, int exemplar_width, int exemplar_height,
                           const std::filesystem::path& path) {
  if (image.channels < 2)
    throw UserError(path.string() + ": a coordinate map needs 2 channels (x, y), this has " +
                    std::to_string(image.channels));
  CoordMap map(image.width, image.height);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const float cx = image.at(x, y, 0), cy = image.at(x, y, 1);
      const long ix = std::lround(cx), iy = std::lround(cy);
      if (!std::isfinite(cx) || !std::isfinite(cy) || ix < 0 || iy < 0 || ix >= exemplar_width || iy >= exemplar_height)
        throw UserError(path.string() + ": pixel (" + std::to_string(x) + ", " + std::to_string(y) +
                        ") points at (" + std::to_string(cx) + ", " + std::to_string(cy) +
                        "), outside the " + std::to_string(exemplar_width) + "x" + std::to_string(exemplar_height) +
                        " exemplar");
      map.at(x, y) = Coord{static_cast<std::uint16_t>(ix), static_cast<std::uint16_t>(iy)};
    }
  return map;
}

}  // namespace proctex::synth
