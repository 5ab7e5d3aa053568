#include "proctex/rd/colormap.h"

#include <algorithm>
#include <cctype>

#include "proctex/base/error.h"

namespace proctex::rd {
namespace {

struct NamedMap {
  std::string name;
  std::vector<const char*> hex;
};

const std::vector<NamedMap>& named_maps() {
  static const std::vector<NamedMap> maps = {
      {"grey", {"000000", "ffffff"}},
      {"zebra", {"f4f1ea", "f4f1ea", "141210", "141210"}},
      {"cheetah", {"2b1a0e", "8a5a2b", "d9a857", "e8c27a"}},
      {"heat", {"000000", "7a0c02", "e0460b", "fcc22b", "ffffe0"}},
      {"ocean", {"03142e", "0b4f6c", "20a4b5", "bfeee6"}},
      {"coral", {"3b0a0a", "a8321d", "f08a4b", "fbe3c0"}},
  };
  return maps;
}

bool parse_hex(std::string item, std::array<float, 3>& rgb) {
  if (!item.empty() && item[0] == '#') item.erase(0, 1);
  if (item.size() != 6) return false;
  for (char c : item)
    if (!std::isxdigit(static_cast<unsigned char>(c))) return false;
  for (int i = 0; i < 3; ++i)
    rgb[static_cast<std::size_t>(i)] =
        static_cast<float>(std::stoi(item.substr(static_cast<std::size_t>(2 * i), 2), nullptr, 16)) /
        255.0f;
  return true;
}

}  // namespace

const std::vector<std::string>& colormap_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const NamedMap& m : named_maps()) n.push_back(m.name);
    return n;
  }();
  return names;
}

Colormap parse_colormap(const std::string& text) {
  Colormap map;
  for (const NamedMap& m : named_maps()) {
    if (m.name != text) continue;
    for (const char* hex : m.hex) {
      std::array<float, 3> rgb{};
      parse_hex(hex, rgb);
      map.stops.push_back(rgb);
    }
    return map;
  }
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string item = text.substr(start, comma - start);
    std::array<float, 3> rgb{};
    if (!parse_hex(item, rgb)) {
      std::string names;
      for (const std::string& n : colormap_names()) names += (names.empty() ? "" : ", ") + n;
      throw SettingError("colormap", text, ": '" + item +
                      "' is neither a colour map (" + names +
                      ") nor a colour as six hex digits (like f2d9a0)");
    }
    map.stops.push_back(rgb);
    start = comma + 1;
  }
  if (map.stops.size() < 2)
    throw SettingError("colormap", text, ": give at least two colours");
  return map;
}

std::array<float, 2> value_range(const std::vector<float>& values) {
  if (values.empty()) return {0.0f, 0.0f};
  std::vector<float> sorted = values;
  const std::size_t last = sorted.size() - 1;
  const std::size_t lo = last / 200, hi = last - last / 200;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(lo), sorted.end());
  const float low = sorted[lo];
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(hi), sorted.end());
  return {low, sorted[hi]};
}

image::Image apply_colormap(const std::vector<float>& values, int width, int height,
                            const Colormap& map, float lo, float hi) {
  image::Image out(width, height, 3);
  const float segments = static_cast<float>(map.stops.size() - 1);
  const float scale = hi > lo ? 1.0f / (hi - lo) : 0.0f;
  for (std::size_t i = 0; i < out.pixel_count(); ++i) {
    const float t = hi > lo ? std::clamp((values[i] - lo) * scale, 0.0f, 1.0f) : 0.5f;
    const float f = t * segments;
    const std::size_t k = std::min(static_cast<std::size_t>(f), map.stops.size() - 2);
    const float w = f - static_cast<float>(k);
    for (std::size_t c = 0; c < 3; ++c)
      out.pixels[3 * i + c] = map.stops[k][c] + w * (map.stops[k + 1][c] - map.stops[k][c]);
  }
  return out;
}

}  // namespace proctex::rd
