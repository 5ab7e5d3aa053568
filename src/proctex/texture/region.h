#pragma once
// A region of a surface that a texture marks, for the geodesic distance's sources given as a
// texture (`--geodesic-from REGION.ptl`, a scene's `geodesic_from = ["REGION.ptl"]`): the points
// where the luminance of its colour is above 0.5, e.g. `color = vec3(step(0.8, P.y));`. It is
// shaded at P = Pref = each point, N = its normal, with its uniforms' defaults.
#include <string>
#include <vector>

#include "proctex/base/vec.h"

namespace proctex::texture {

// Whether each point (with its normal) is in the region one of the textures at `paths` marks;
// empty when there are none. UserError naming the file when one does not compile or reads a
// surface field (a region is given by position and normal).
std::vector<bool> texture_region(const std::vector<std::string>& paths, const std::vector<Vec3f>& points,
                                 const std::vector<Vec3f>& normals, int threads = 0);

}  // namespace proctex::texture
