// Turing's two-morphogen model as Turk (1991) used it for spots.
#include <algorithm>
#include <cmath>

#include "proctex/base/hash.h"
#include "proctex/rd/builtin_models.h"
#include "proctex/rd/detail/kernels.h"

namespace proctex::rd {
namespace {

class TuringReaction final : public RowReaction {
 public:
  explicit TuringReaction(detail::TuringConstants k)
      : k_(k), kernels_(detail::row_kernels(active_isa())) {}
  void react(const ReactRow& row) override { kernels_.turing(row, k_); }
  bool fuses_diffusion() const override { return true; }

 private:
  detail::TuringConstants k_;
  const detail::RowKernels& kernels_;
};

class TuringModel final : public Model {
 public:
  TuringModel()
      : Model({"a", "b"},
              {{"s", 0.0125f, "reaction speed: smaller s gives larger spots"},
               {"Da", 0.125f, "diffusion rate of a"},
               {"Db", 0.03125f, "diffusion rate of b"},
               {"alpha", 16.0f, "the constant of a's reaction (Turk's 16)"},
               {"beta", 12.0f, "mean of the per-cell constant beta"},
               {"beta_spread", 0.1f, "beta is uniform in beta +- beta_spread, fixed over time"},
               {"a0", 4.0f, "starting value of a"},
               {"b0", 4.0f, "starting value of b"},
               {"h", 1.0f, "grid spacing"}}) {}

  std::string name() const override { return "turing"; }
  std::vector<float> diffusion() const override { return {get("Da"), get("Db")}; }
  // The pattern's growth rate scales with s. At Turk's parameters the uniform state is exactly
  // marginally stable (Da = 4 Db), so spots grow only from cells whose random beta is above
  // its mean; they have settled by about 50 / s steps, and the budget doubles that.
  int default_steps(const Domain&) const override {
    return static_cast<int>(std::clamp(100.0f / get("s"), 1000.0f, 200000.0f));
  }
  std::string display_species() const override { return "b"; }

  Grid initial_state(const Domain& domain, const InitialState& init,
                     std::uint64_t) const override {
    Grid grid(domain.width(), domain.height(), species());
    std::fill(grid.planes[0].begin(), grid.planes[0].end(), get("a0"));
    std::fill(grid.planes[1].begin(), grid.planes[1].end(), get("b0"));
    // A disturbance raises b, which the activator a answers by falling: spots start there.
    const std::vector<float> weight = domain.disturbance(init);
    for (std::size_t i = 0; i < weight.size(); ++i) grid.planes[1][i] += 4.0f * weight[i];
    return grid;
  }

  std::vector<std::vector<float>> cell_data(const Domain& domain,
                                            std::uint64_t seed) const override {
    SplitMix64 random(mix64(seed ^ 0x7475726b31393931ull));  // "turk1991"
    std::vector<float> beta(domain.cell_count());
    const float mean = get("beta"), spread = get("beta_spread");
    for (float& b : beta) b = mean + spread * (2.0f * random.uniform() - 1.0f);
    return {std::move(beta)};
  }

  std::unique_ptr<RowReaction> reaction(const Domain&) const override {
    return std::make_unique<TuringReaction>(detail::TuringConstants{get("s"), get("alpha")});
  }
};

}  // namespace

std::unique_ptr<Model> make_turing_model() { return std::make_unique<TuringModel>(); }

}  // namespace proctex::rd
