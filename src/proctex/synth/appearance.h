#pragma once
// How an exemplar level is matched. Each exemplar pixel has a tap vector, and a match compares
// the tap vectors over a small square around two pixels:
//   appearance space (Lefebvre and Hoppe 2006, "Appearance-Space Texture Synthesis"): the tap
//     vector is the pixel's colour neighbourhood projected onto its 8 principal axes, so a 3x3
//     match sees as far as a 7x7 colour one would, at 72 numbers;
//   colour space: the tap vector is the colour itself, over a 5x5 square, which compares
//     exactly what a viewer (and the score) sees; used on the finest level.
#include <cstdint>
#include <vector>

#include "proctex/image/image.h"
#include "proctex/synth/pyramid.h"
#include "proctex/synth/vector_set.h"

namespace proctex::synth {

inline constexpr int kFeatureDims = 8;   // an appearance vector
inline constexpr int kMaxMatchDims = 128;  // the longest match vector (5x5 taps of 4 channels, padded)

struct MatchSpace {
  int width = 0, height = 0;
  int tap_dims = 0;  // floats per tap vector
  int side = 0;      // the match square's side (odd)
  std::vector<float> taps;  // width * height * tap_dims
  // Per pixel, the side x side tap vectors around it, row by row, then zeros up to a multiple of
  // 8 (so distances run in 8 lanes).
  VectorSet matches;
  // For each pixel, the k other pixels whose match vectors are nearest (Tong et al. 2002's
  // k-coherence sets), excluding pixels closer than 2 in x and y (around the wrap too); each row
  // has k entries, padded with the pixel itself when the exemplar is too small.
  std::vector<std::uint32_t> similar;
  int k = 0;

  const float* tap(int x, int y) const {
    return &taps[(static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) *
                 static_cast<std::size_t>(tap_dims)];
  }
};

// The length of a match vector of side x side taps of tap_dims floats, padded to a multiple of 8.
inline int padded_match_dims(int side, int tap_dims) { return (side * side * tap_dims + 7) / 8 * 8; }

// For each of the width x height pixels whose match vectors `matches` holds (row-major), its k
// nearest other pixels by those vectors, excluding pixels closer than 2 in x and y (around the
// wrap when edges wrap); k entries per pixel, padded with the pixel itself. Parallel, and the
// same for any thread count.
std::vector<std::uint32_t> similar_sets(const VectorSet& matches, int width, int height, Edges edges, int k,
                                        int threads);

// `neighbourhood`: the side of the colour square each appearance vector summarises (odd);
// `edges`: how squares past the exemplar's edge are read (wrap for a seamless exemplar).
MatchSpace appearance_space(const image::Image& exemplar, int neighbourhood, Edges edges, int k, int threads);

// Colour taps over a 5x5 square; only for exemplars of at most 4 channels (kMaxMatchDims).
MatchSpace colour_space(const image::Image& exemplar, Edges edges, int k, int threads);
inline constexpr int kColourSide = 5;

}  // namespace proctex::synth
