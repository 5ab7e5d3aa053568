#pragma once
// How evenly points and cells are spread, for tests, benchmarks and `proctex surface`.
#include <vector>

#include "proctex/base/vec.h"

namespace proctex::surface {

// Standard deviation over mean (0 for an empty list or a zero mean).
double coefficient_of_variation(const std::vector<double>& values);

// Each point's distance (in space) to its nearest other point, looked for within 2, then 8
// spacings; points with none that near are left out.
std::vector<double> nearest_neighbour_distances(const std::vector<Vec3f>& points, float spacing);

// The coefficient of variation of those distances: 0 for a perfect lattice, about 0.52 for
// points thrown at random (a Poisson process in the plane).
double nearest_neighbour_cv(const std::vector<Vec3f>& points, float spacing);

}  // namespace proctex::surface
