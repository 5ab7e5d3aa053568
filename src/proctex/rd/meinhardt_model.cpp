// Meinhardt's five-chemical stripe model as Turk (1991) used it.
#include <algorithm>
#include <cmath>

#include "proctex/base/hash.h"
#include "proctex/rd/builtin_models.h"
#include "proctex/rd/detail/kernels.h"

namespace proctex::rd {
namespace {

class MeinhardtReaction final : public RowReaction {
 public:
  explicit MeinhardtReaction(detail::MeinhardtConstants k)
      : k_(k), kernels_(detail::row_kernels(active_isa())) {}
  void react(const ReactRow& row) override { kernels_.meinhardt(row, k_); }
  bool fuses_diffusion() const override { return true; }

 private:
  detail::MeinhardtConstants k_;
  const detail::RowKernels& kernels_;
};

class MeinhardtModel final : public Model {
 public:
  MeinhardtModel()
      : Model({"a", "b", "c", "d", "e"},
              {{"p1", 0.04f, "decay rate of the activators a and b"},
               {"p2", 0.06f, "decay rate of the inhibitor c"},
               {"p3", 0.04f, "rate at which d follows a and e follows b"},
               {"D1", 0.009f, "diffusion rate of a and b"},
               {"D2", 0.2f, "diffusion rate of d and e"},
               {"rate", 0.01f, "autocatalysis constant"},
               {"spread", 0.01f, "the per-cell random factor is uniform in 1 +- spread"},
               {"h", 1.0f, "grid spacing"}}) {}

  std::string name() const override { return "meinhardt"; }
  std::vector<float> diffusion() const override {
    const float d1 = get("D1"), d2 = get("D2");
    return {d1, d1, 0.0f, d2, d2};
  }
  int default_steps(const Domain&) const override { return 30000; }
  std::string display_species() const override { return "a"; }

  // The semi-stable equilibrium: a = b = d = e = p2 / (2 p1), c = 2 rate a^3 / p2.
  Grid initial_state(const Domain& domain, const InitialState& init,
                     std::uint64_t) const override {
    Grid grid(domain.width(), domain.height(), species());
    const float a = get("p2") / (2.0f * get("p1"));
    const float c = 2.0f * get("rate") * a * a * a / get("p2");
    const float start[] = {a, a, c, a, a};
    for (std::size_t s = 0; s < 5; ++s)
      std::fill(grid.planes[s].begin(), grid.planes[s].end(), start[s]);
    const std::vector<float> weight = domain.disturbance(init);
    for (std::size_t i = 0; i < weight.size(); ++i) grid.planes[0][i] += a * weight[i];
    return grid;
  }

  std::vector<std::vector<float>> cell_data(const Domain& domain,
                                            std::uint64_t seed) const override {
    SplitMix64 random(mix64(seed ^ 0x6d65696e68617264ull));  // "meinhard"
    std::vector<float> factor(domain.cell_count());
    const float spread = get("spread");
    for (float& f : factor) f = 1.0f + spread * (2.0f * random.uniform() - 1.0f);
    return {std::move(factor)};
  }

  std::unique_ptr<RowReaction> reaction(const Domain&) const override {
    return std::make_unique<MeinhardtReaction>(
        detail::MeinhardtConstants{get("p1"), get("p2"), get("p3"), get("rate")});
  }
};

}  // namespace

std::unique_ptr<Model> make_meinhardt_model() { return std::make_unique<MeinhardtModel>(); }

}  // namespace proctex::rd
