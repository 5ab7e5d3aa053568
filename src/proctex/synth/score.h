#pragma once
// The quality score of a texture synthesis result: how closely its neighbourhoods resemble the
// exemplar's, how much of the exemplar it draws on, its colours, its wrap seam and its verbatim
// copies. Every number has one definition, below and in docs/synth.md ("Scoring").
//
// N is options.neighbourhood (odd), r = N / 2. A neighbourhood is the N x N square of every
// channel around a centre, as one vector (square_offsets, gather). The distance of two
// neighbourhoods is their RMS difference per value: sqrt(|a - b|^2 / dims), dims = N * N *
// channels.
//
//   Exemplar neighbourhoods  every centre whose square lies inside the exemplar (no edge rule):
//                            x in [r, W - r), y in [r, H - r), the "valid centres".
//   Output samples           interior centres (the square inside the output) on a regular grid
//                            x = r + i s, y = r + j s. The stride s is the smallest giving at most
//                            max_samples samples, unless that leaves fewer than 4 samples per
//                            coverage block; then it is the largest stride giving at least 4 per
//                            block (1, every interior centre, if even that is too few).
//   exemplar_distance        the leave-one-out normaliser: over the exemplar's valid centres on
//                            the grid of the smallest stride giving at most max_samples, the mean
//                            distance to the nearest exemplar neighbourhood whose centre is at
//                            least r + 1 pixels away in x or in y (|dx| > r or |dy| > r), so the
//                            two squares share at most r of N columns (or rows): under half.
//                            Samples with no such centre are left out. When the exemplar repeats
//                            itself exactly this is 0; it is then taken as 1/255 (one 8-bit step),
//                            so the ratios below stay finite.
//   coherence_mean, _p90     each output sample's distance to its nearest exemplar neighbourhood
//                            (exact search), their mean and 90th percentile (nearest rank: the
//                            ceil(0.9 n)-th smallest), divided by exemplar_distance. About 1: as
//                            close to the exemplar as the exemplar is to itself; 0: verbatim.
//   coverage                 the valid centres cut into blocks of B x B centres, B = r + 1, from
//                            the first valid centre (the last row and column of blocks may be
//                            smaller); the share of blocks holding the nearest match of at least
//                            one output sample.
//   histogram_distance       joint colour histograms of every pixel of each image, 8 bins per
//                            channel over [0, 1] (values clamped, NaN in bin 0), of the first 3
//                            channels (images of 1 or 2 channels: the first; alpha is ignored),
//                            normalised to sum 1; half their L1 distance (total variation: 0
//                            equal, 1 disjoint).
//   seam_ratio               options.tileable only: the output's centres within r of an edge
//                            (their squares cross the wrap, read with Edges::wrap), every k-th in
//                            scanline order with the least k giving at most max_samples; their
//                            mean distance to the nearest exemplar neighbourhood over the output
//                            samples' mean distance (both unnormalised; each floored at 1/255).
//                            About 1: the wrap is as invisible as the interior. (A verbatim
//                            tiling of a tileable exemplar scores well above 1: its interior is
//                            copied, at distance 0, but the neighbourhoods across the exemplar's
//                            own wrap are not among the exemplar's.)
//   islands                  options.coords only (the exemplar pixel each output pixel shows):
//                            4-neighbouring output pixels p, q are joined when coord(q) -
//                            coord(p) == q - p modulo the exemplar's width and height (verbatim
//                            continuity; the modulo makes an exemplar tiled across the output one
//                            island); with tileable, across the output's wrap too. largest_share
//                            is the largest island's pixels over the output's, mean_pixels the
//                            output's pixels over count, count the number of islands.
//
// The searches run on options.threads threads (0: all); every sample is searched on its own and
// the sums are taken in sample order, so the Score is the same for any thread count.
#include <cstddef>
#include <optional>
#include <string>

#include "proctex/base/error.h"
#include "proctex/image/image.h"
#include "proctex/synth/coord_map.h"

namespace proctex::synth {

struct ScoreOptions {
  int neighbourhood = 7;  // N, odd: N x N colour neighbourhoods
  std::size_t max_samples = 16384;
  bool tileable = false;            // the output wraps: measure its seam (and join islands across it)
  const CoordMap* coords = nullptr;  // the exemplar pixel of every output pixel, for islands
  int threads = 0;                   // 0: all hardware threads
};

struct IslandStats {
  double largest_share = 0.0;
  double mean_pixels = 0.0;
  std::size_t count = 0;
};

struct Score {
  double coherence_mean = 0.0, coherence_p90 = 0.0;
  double coverage = 0.0;
  double histogram_distance = 0.0;
  std::optional<double> seam_ratio;
  std::optional<IslandStats> islands;
  double exemplar_distance = 0.0;  // the leave-one-out normaliser, RMS per value
  std::size_t samples = 0;         // output samples searched (not counting the seam's)
};

// Which input a ScoreInputError is about, so that the command can name its file.
enum class ScoreInput { exemplar, output, coords };

// A bad input: too small for the neighbourhoods, channels that differ from the exemplar's, a
// coordinate map of another size than the output or pointing outside the exemplar. what() is
// "exemplar: " (or "output: ", "coordinate map: ") followed by detail().
class ScoreInputError : public UserError {
 public:
  ScoreInputError(ScoreInput input, const std::string& detail);
  ScoreInput input() const { return input_; }
  const std::string& detail() const { return detail_; }

 private:
  ScoreInput input_;
  std::string detail_;
};

// Throws ScoreInputError for a bad input and UserError for an even or too small neighbourhood.
Score score_synthesis(const image::Image& exemplar, const image::Image& output, const ScoreOptions& options);

// histogram_distance above, of any two images (of the same channel count; any sizes).
double histogram_distance(const image::Image& a, const image::Image& b);

}  // namespace proctex::synth
