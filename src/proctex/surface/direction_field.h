#pragma once
// Tangent direction fields over a point hierarchy (Turk 2001, section 4): a few key directions
// are laid on the coarsest level and the rest is filled in by repeated smoothing there (each
// vector the normalised mean of its neighbours', in its own tangent plane; the keys stay), then
// the field is carried to each finer level (new points start from their coarser neighbours) and
// smoothed again. Singular points, which every field on a sphere has, are left where the
// smoothing puts them: a vector whose neighbours cancel keeps its previous direction.
#include <string_view>
#include <vector>

#include "proctex/base/vec.h"
#include "proctex/surface/cells.h"
#include "proctex/surface/hierarchy.h"

namespace proctex::surface {

// A direction the field must take near a place: at the nearest point of each level.
struct DirectionKey {
  Vec3f position, direction;
};

// `direction` with the normal's part removed and made unit; the zero vector when it lies (almost)
// along the normal, so it says nothing about the tangent plane.
Vec3f tangent_direction(const Vec3f& direction, const Vec3f& normal);

// The named fields of `--direction`: "along-x|y|z" (the axis in each tangent plane) and
// "around-x|y|z" (circling the axis through the centre of the cells' bounding box).
bool is_direction_preset(std::string_view spec);
// The preset's unit tangent vector at each cell; UserError, naming the spec and the choices, for
// anything that is not a preset.
std::vector<Vec3f> preset_directions(std::string_view spec, const CellGraph& cells);

// `passes` Jacobi passes of smoothing on one level's cells; `fixed[i]` vectors stay. Vectors
// start from `field` (zero: unknown). The same bits for any thread count.
std::vector<Vec3f> smooth_directions(const CellGraph& cells, std::vector<Vec3f> field, const std::vector<char>& fixed,
                                     int passes, int threads = 0);

// The field on every level of the hierarchy, finest first. `keys` are fixed at the nearest
// coarsest point; `guide` (optional, one vector per finest-level point, such as a preset or a
// PTL texture's) is fixed wherever it is tangent enough, on every level. At least one key or
// one usable guide vector is needed (a UserError otherwise).
std::vector<std::vector<Vec3f>> hierarchy_directions(const PointHierarchy& hierarchy,
                                                     const std::vector<DirectionKey>& keys,
                                                     const std::vector<Vec3f>& guide, int passes = 40,
                                                     int threads = 0);

}  // namespace proctex::surface
