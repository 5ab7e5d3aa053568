#pragma once
// Example-based texture synthesis on images: a new texture of any size that looks like the
// exemplar without repeating it. Both methods produce exemplar coordinates (coord_map.h); the
// colours, and any companion map, follow from them.
#include <cstdint>
#include <functional>
#include <optional>
#include <string_view>

#include "proctex/image/image.h"
#include "proctex/synth/coord_map.h"

namespace proctex::synth {

enum class Method {
  coherence,  // upsampled, jittered coordinates corrected by k-coherent candidates (default)
  wei_levoy,  // Wei and Levoy (2000): scanline order, causal neighbourhoods, the reference
};
enum class Search { exhaustive, tree };

// "coherence" or "wei-levoy"; "exhaustive" or "tree". Nothing for any other name.
std::optional<Method> parse_method(std::string_view name);
std::optional<Search> parse_search(std::string_view name);

struct SynthOptions {
  int width = 0, height = 0;
  Method method = Method::coherence;
  int levels = 0;         // pyramid levels; 0 chooses from the exemplar's size
  int neighbourhood = 0;  // odd; 0: 5 for coherence (the colour square an appearance vector sums up),
                          // 9 for Wei-Levoy (its causal square at the current level)
  Search search = Search::tree;  // Wei-Levoy only
  float jitter = 0.0f;    // coherence: extra scatter of coordinates on the coarse levels, 0..1 (0: none;
                          // the quilted start already varies the output)
  int passes = 2;         // coherence: correction passes per level
  int similar = 2;        // coherence: k of the k-coherence sets
  bool tileable = false;  // the output wraps seamlessly (Wei-Levoy's output always does)
  std::uint64_t seed = 1;
  int threads = 0;        // 0: all; the result is the same for any number
  std::function<void(double)> progress;  // called with the share done, 0..1
};

struct SynthResult {
  CoordMap coords;     // the exemplar pixel of every output pixel
  image::Image image;  // the output, the exemplar's channels
};

// Throws UserError for options out of range (the message names the option and the value).
SynthResult synthesize(const image::Image& exemplar, const SynthOptions& options);

// The smallest exemplar side accepted, and the largest output side.
inline constexpr int kMinExemplarSide = 32;
inline constexpr int kMaxExemplarSide = 8192;
inline constexpr int kMaxOutputSide = 16384;

}  // namespace proctex::synth
