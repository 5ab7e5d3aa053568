#pragma once
// The image score's coherence (score.h), measured on a surface: each sampled point's 7x7
// neighbourhood flattened into its tangent plane along the field (surface_neighbourhood.h), its
// RMS distance to the nearest exemplar neighbourhood, over the exemplar's own leave-one-out
// distance. Points whose square is not fully covered (at a rim) are left out.
#include <vector>

#include "proctex/base/vec.h"
#include "proctex/image/image.h"
#include "proctex/surface/cells.h"

namespace proctex::synth {

struct SurfaceScore {
  double coherence_mean = 0.0;
  std::size_t samples = 0;  // points measured
  // The image score's histogram_distance (score.h) between the exemplar's pixels and the
  // points' colours (those in `include`): whether the texture's colours come in the exemplar's
  // proportions (a brick wall's thin mortar, which a smooth patchwork lacks).
  double histogram_distance = 0.0;
};

// colours: exemplar channels per point of `cells`; field: a unit tangent per point. At most
// max_samples points, evenly spread through the index range.
// `include` (optional, one flag per point) restricts the measure to a region.
SurfaceScore score_on_surface(const image::Image& exemplar, const surface::CellGraph& cells,
                              const std::vector<Vec3f>& field, const std::vector<float>& colours,
                              const std::vector<char>* include = nullptr, std::size_t max_samples = 4096,
                              int threads = 0);

}  // namespace proctex::synth
