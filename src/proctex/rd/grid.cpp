#include "proctex/rd/grid.h"

#include <cmath>
#include <utility>

namespace proctex::rd {

Grid::Grid(int w, int h, std::vector<std::string> names)
    : width(w), height(h), species(std::move(names)) {
  // Each plane made in place: assign() from one prototype would fill a plane more than needed.
  planes.reserve(species.size());
  for (std::size_t s = 0; s < species.size(); ++s) planes.emplace_back(cell_count(), 0.0f);
}

int Grid::find(std::string_view name) const {
  for (std::size_t s = 0; s < species.size(); ++s)
    if (species[s] == name) return static_cast<int>(s);
  return -1;
}

bool Grid::all_finite() const {
  for (const auto& plane : planes) {
    // Summing x - x is NaN exactly when some x is NaN or infinite, and vectorises.
    float probe = 0.0f;
    for (float v : plane) probe += v - v;
    if (probe != 0.0f) return false;
  }
  return true;
}

}  // namespace proctex::rd
