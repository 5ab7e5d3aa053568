#include "proctex/surface/hierarchy.h"

#include <string>

#include "proctex/base/error.h"
#include "proctex/base/hash.h"
#include "proctex/surface/relax.h"

namespace proctex::surface {

void check_hierarchy_options(const HierarchyOptions& options) {
  if (options.levels < 1 || options.levels > 16)
    throw UserError("--levels " + std::to_string(options.levels) + ": give 1 to 16");
  if (options.finest < 64 || options.finest > (std::size_t{1} << 24))
    throw UserError("--vertices " + std::to_string(options.finest) + ": give 64 to 16777216");
}

PointHierarchy build_hierarchy(const SurfaceMesh& mesh, const HierarchyOptions& options) {
  check_hierarchy_options(options);
  PointHierarchy h;
  // Each level about 4x the one above: counts[l] = finest / 4^l, finest first.
  std::size_t count = options.finest;
  for (int l = 0; l < options.levels; ++l, count /= 4) h.counts.push_back(count);
  if (h.counts.back() < 16)
    throw UserError("--vertices " + std::to_string(options.finest) + " over " + std::to_string(options.levels) +
                    " levels leaves " + std::to_string(h.counts.back()) +
                    " points on the coarsest level; it needs at least 16 (more vertices or fewer levels)");
  h.relax_passes.assign(static_cast<std::size_t>(options.levels), 0);
  for (int l = options.levels - 1; l >= 0; --l) {
    const std::size_t kept = h.points.size(), wanted = h.counts[static_cast<std::size_t>(l)];
    // A seed of its own per level, so a level's new points do not repeat the coarser ones'.
    std::vector<SurfacePoint> added =
        random_points(mesh, wanted - kept, mix64(options.seed ^ (0x5eed0000ull + static_cast<std::uint64_t>(l))),
                      options.threads);
    sort_spatially(added);  // the new points in space order; the coarser ones keep their indices
    h.points.insert(h.points.end(), added.begin(), added.end());
    RelaxOptions relax_options;
    relax_options.iterations = options.relax_iterations;
    relax_options.fixed = kept;
    relax_options.threads = options.threads;
    h.relax_passes[static_cast<std::size_t>(l)] = relax(mesh, h.points, relax_options).passes;
  }
  CellOptions cell_options;
  cell_options.threads = options.threads;
  for (int l = 0; l < options.levels; ++l) {
    const std::size_t n = h.counts[static_cast<std::size_t>(l)];
    h.levels.push_back(build_cells(mesh, std::vector<SurfacePoint>(h.points.begin(), h.points.begin() + static_cast<std::ptrdiff_t>(n)),
                                   cell_options));
  }
  return h;
}

}  // namespace proctex::surface
