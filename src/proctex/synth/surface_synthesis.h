#pragma once
// Texture synthesis directly on a surface (Turk 2001, "Texture Synthesis on Surfaces"): the
// points of a nested hierarchy are coloured level by level, coarse to fine, each level's points in
// order of their sweep distance, so that a point's coloured neighbours lie upstream along the
// direction field. A point's neighbourhood is flattened into its tangent plane (one axis along the
// field): the causal part at its own level (samples whose triangle is coloured) and the full square
// on the coarser level; the point takes the exemplar pixel (at the matching pyramid level) whose
// neighbourhood matches best over the samples that are known.
//   search exhaustive: every exemplar pixel (the reference);
//   search tree (default, accelerated): the candidates the coloured neighbours propose (the pixel
//     continuing each one's patch, at this level and, doubled, from the coarser level), and their
//     most similar exemplar pixels, as in the image method's k-coherence.
#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "proctex/image/image.h"
#include "proctex/surface/hierarchy.h"
#include "proctex/synth/coord_map.h"
#include "proctex/synth/synthesis.h"

namespace proctex::synth {

struct SurfaceSynthOptions {
  int neighbourhood = 5;  // the side of the square at a point's own level (odd); the coarser square is 3
  Search search = Search::tree;
  int passes = 1;          // 2: a second pass per level with full neighbourhoods
  int similar = 8;  // see cli/synth_surface.h
  std::uint64_t seed = 1;
  int threads = 0;
  std::function<void(double)> progress;
};

// UserError, naming the option as the command does, for a neighbourhood that is not odd from 3
// to 15, passes outside 1..4, similar outside 0..16 or negative threads. synthesize_on_surface
// checks too; callers check first to fail before the slower points are made.
void check_surface_synth_options(const SurfaceSynthOptions& options);

struct SurfaceSynthLevel {
  std::vector<Coord> coords;  // per point of the level: its exemplar pixel at that pyramid level
  std::vector<float> colours; // per point, the exemplar's channels
  double mean_distance = 0.0; // RMS per value of the chosen matches, over the known samples
  double seconds = 0.0;
};

// `field` and `sweep` per level, finest first (surface::hierarchy_directions, sweep_distances).
// Result per level, finest first.
std::vector<SurfaceSynthLevel> synthesize_on_surface(const image::Image& exemplar, const surface::PointHierarchy& hierarchy,
                                                     const std::vector<std::vector<Vec3f>>& field,
                                                     const std::vector<std::vector<float>>& sweep,
                                                     const SurfaceSynthOptions& options);

}  // namespace proctex::synth
