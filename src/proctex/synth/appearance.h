#pragma once
// Appearance space (Lefebvre and Hoppe 2006, "Appearance-Space Texture Synthesis"): each
// exemplar pixel is described by its colour neighbourhood projected onto the few principal axes
// that hold most of its variance, so a small vector carries the local structure; matching 3x3
// neighbourhoods of such vectors sees as far as much larger colour neighbourhoods would.
#include <cstdint>
#include <vector>

#include "proctex/image/image.h"
#include "proctex/synth/pyramid.h"
#include "proctex/synth/vector_set.h"

namespace proctex::synth {

inline constexpr int kFeatureDims = 8;                    // appearance vector per pixel
inline constexpr int kMatchTaps = 9;                      // 3x3 appearance vectors per match
inline constexpr int kMatchDims = kFeatureDims * kMatchTaps;

// An exemplar level in appearance space.
struct AppearanceLevel {
  int width = 0, height = 0;
  std::vector<float> features;  // width * height * kFeatureDims
  VectorSet matches;            // per pixel, the 3x3 features around it (kMatchDims)
  // For each pixel, up to k other pixels whose match vectors are nearest (Tong et al. 2002's
  // k-coherence sets), excluding pixels closer than 2 in x and y (around the wrap too); each row has k entries, padded
  // with the pixel itself when the exemplar is too small.
  std::vector<std::uint32_t> similar;
  int k = 0;

  const float* feature(int x, int y) const {
    return &features[(static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) *
                     kFeatureDims];
  }
};

// `neighbourhood`: the side of the colour square each feature summarises (odd); `edges`: how
// squares past the exemplar's edge are read (wrap for a seamless exemplar).
AppearanceLevel appearance_level(const image::Image& exemplar, int neighbourhood, Edges edges, int k, int threads);

}  // namespace proctex::synth
