// The Gray-Scott model in Pearson's (1993) units and its pattern classes.
#include <algorithm>
#include <cmath>

#include "proctex/base/hash.h"
#include "proctex/base/parallel.h"
#include "proctex/rd/builtin_models.h"
#include "proctex/rd/detail/kernels.h"

namespace proctex::rd {
namespace {

class GrayScottReaction final : public RowReaction {
 public:
  explicit GrayScottReaction(detail::GrayScottConstants k)
      : k_(k), kernels_(detail::row_kernels(active_isa())) {}
  void react(const ReactRow& row) override { kernels_.gray_scott(row, k_); }
  bool fuses_diffusion() const override { return true; }

 private:
  detail::GrayScottConstants k_;
  const detail::RowKernels& kernels_;
};

class GrayScottModel final : public Model {
 public:
  // Pearson: Du = 2e-5, Dv = 1e-5 on a 2.5 x 2.5 domain of 256 x 256 cells, dt = 1.
  GrayScottModel()
      : Model({"u", "v"},
              {{"F", 0.035f, "feed rate of u"},
               {"k", 0.065f, "kill rate of v (v decays at F + k)"},
               {"Du", 2e-5f, "diffusion rate of u"},
               {"Dv", 1e-5f, "diffusion rate of v"},
               {"h", 2.5f / 256.0f, "grid spacing (Pearson: 2.5 / 256)"},
               {"seeds", 24.0f, "random start: number of square seeds per 256 x 256 cells"}}) {}

  std::string name() const override { return "gray-scott"; }
  std::vector<float> diffusion() const override { return {get("Du"), get("Dv")}; }
  int default_steps(const Domain&) const override { return 10000; }
  std::string display_species() const override { return "v"; }

  // u = 1, v = 0, disturbed to u = 1/2, v = 1/4 (Pearson's perturbation) in squares of 10 x 10
  // cells at random places (Random), in a disc (Spot) or by an image; then +-1% noise.
  Grid initial_state(const Domain& domain, const InitialState& init,
                     std::uint64_t seed) const override {
    Grid grid(domain.width(), domain.height(), species());
    std::vector<float> weight = domain.disturbance(init);
    SplitMix64 random(mix64(seed ^ 0x7065617273303933ull));  // "pears093"
    if (init.kind == InitialState::Kind::Random) {
      const double area = static_cast<double>(domain.cell_count()) / (256.0 * 256.0);
      const int squares = std::max(1, static_cast<int>(std::lround(get("seeds") * area)));
      domain.add_patches(weight, squares, 100, random);
    }
    // Two draws per cell, in cell order; chunks skip to their first cell's draws, so that the
    // start is the same on any number of threads (at 4096x4096 it is a fifth of a run's time).
    parallel_for_chunks(grid.cell_count(), std::size_t{1} << 18, 0, [&](std::size_t begin, std::size_t end) {
      SplitMix64 chunk = random;
      chunk.skip(2 * begin);
      for (std::size_t i = begin; i < end; ++i) {
        const float w = weight[i];
        grid.planes[0][i] = (1.0f - 0.5f * w) * (1.0f + 0.02f * (chunk.uniform() - 0.5f));
        grid.planes[1][i] = 0.25f * w * (1.0f + 0.02f * (chunk.uniform() - 0.5f));
      }
    });
    return grid;
  }

  std::unique_ptr<RowReaction> reaction(const Domain&) const override {
    return std::make_unique<GrayScottReaction>(detail::GrayScottConstants{get("F"), get("k")});
  }
};

}  // namespace

std::unique_ptr<Model> make_gray_scott_model() { return std::make_unique<GrayScottModel>(); }

// (F, k) for the pattern classes of Pearson (1993); the class each gives from the random start
// is checked by rd_pattern_test.
const std::vector<Preset>& gray_scott_presets() {
  static const std::vector<Preset> presets = {
      {"spots", {{"F", 0.035f}, {"k", 0.065f}}, "stationary round spots"},
      // Was (0.06, 0.0609), the "U-skate" region: from Pearson's start it fills the grid with
      // high v holding round holes and a few dark lines, not stripes (rd_pattern_test).
      {"stripes", {{"F", 0.042f}, {"k", 0.0625f}}, "stripes and worms that line up"},
      {"mazes", {{"F", 0.029f}, {"k", 0.057f}}, "a labyrinth of connected stripes"},
      // Was (0.078, 0.061): there Pearson's start dies out (v -> 0 everywhere by step 2000).
      {"worms", {{"F", 0.046f}, {"k", 0.065f}}, "separate short worms"},
      {"holes", {{"F", 0.039f}, {"k", 0.058f}}, "round holes in a filled field"},
      {"chaos", {{"F", 0.026f}, {"k", 0.051f}}, "spots and waves that never settle"},
      {"solitons", {{"F", 0.03f}, {"k", 0.062f}}, "isolated spots, spread thinly"},
      {"mitosis", {{"F", 0.0367f}, {"k", 0.0649f}}, "spots that grow and divide"},
  };
  return presets;
}

}  // namespace proctex::rd
