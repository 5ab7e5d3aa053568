#pragma once
// A nested hierarchy of evenly spread points on a surface (Turk 2001, "Texture Synthesis on
// Surfaces", section 3): the coarsest level is random points relaxed by repulsion; each finer
// level keeps every point of the coarser one and adds three times as many, placed by area and
// relaxed while the coarser points stay fixed. Each level has its own cells (neighbour graph).
//
// Points are stored once, coarsest first: level l is the first counts[l] points, so a point's
// index is the same on every level that holds it.
#include <cstdint>
#include <vector>

#include "proctex/surface/cells.h"
#include "proctex/surface/sampling.h"
#include "proctex/surface/surface_mesh.h"

namespace proctex::surface {

struct HierarchyOptions {
  std::size_t finest = 16000;  // points on the finest level
  int levels = 4;
  std::uint64_t seed = 1;
  int relax_iterations = -1;  // per level; see RelaxOptions::iterations
  int threads = 0;
};

struct PointHierarchy {
  std::vector<SurfacePoint> points;  // the finest level's, coarsest first
  std::vector<std::size_t> counts;   // per level, finest first: counts[0] == points.size()
  std::vector<CellGraph> levels;     // per level, finest first; levels[l].sites are the first counts[l] points
  std::vector<int> relax_passes;     // per level, finest first

  int level_count() const { return static_cast<int>(counts.size()); }
};

// UserError for levels outside 1..16 or a finest level outside 64..16777216 points (the
// command's --levels and --vertices).
void check_hierarchy_options(const HierarchyOptions& options);

// UserError as check_hierarchy_options, and when the coarsest level would hold fewer than 16 points.
PointHierarchy build_hierarchy(const SurfaceMesh& mesh, const HierarchyOptions& options);

}  // namespace proctex::surface
