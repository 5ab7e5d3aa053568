#pragma once
// The sweep distance (Turk 2001, section 5): a scalar per point whose gradient follows the
// direction field, so that visiting points by increasing sweep distance crosses the surface along
// the field and a point's already-visited neighbours lie "upstream" of it. Found by relaxation on
// the coarsest level (each point's value becomes the mean, over its neighbours, of theirs plus the
// field's run between them), then carried to each finer level and relaxed again.
#include <vector>

#include "proctex/base/vec.h"
#include "proctex/surface/hierarchy.h"

namespace proctex::surface {

// Per level, finest first; `field` as hierarchy_directions gives it.
std::vector<std::vector<float>> sweep_distances(const PointHierarchy& hierarchy,
                                                const std::vector<std::vector<Vec3f>>& field, int passes = 60,
                                                int threads = 0);

}  // namespace proctex::surface
