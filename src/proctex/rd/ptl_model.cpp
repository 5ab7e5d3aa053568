#include "proctex/rd/ptl_model.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "proctex/base/error.h"
#include "proctex/base/hash.h"
#include "proctex/texture/evaluator.h"
#include "proctex/vm/parameter_values.h"

namespace proctex::rd {
namespace {

constexpr const char* kNames[] = {"a", "b", "c", "d"};

class PtlReaction final : public RowReaction {
 public:
  // On a grid, P = uv = the cell's centre in [0, 1]^2 (y up); on a surface, P is the cell's
  // site and N the surface's normal there.
  PtlReaction(const texture::Texture& texture, const vm::ParameterValues& parameters,
              std::array<float, 4> decay, int count, const Domain& domain)
      : evaluator_(texture, parameters, {}), decay_(decay), count_(count), domain_(domain),
        width_(domain.is_grid() ? static_cast<std::size_t>(domain.width()) : 0),
        scratch_(std::max<std::size_t>(width_, 1) * 6) {
    float* x = scratch_.data();
    for (std::size_t i = 0; i < width_; ++i)
      x[i] = (static_cast<float>(i) + 0.5f) / static_cast<float>(domain.width());
    if (const surface::CellGraph* graph = domain.graph()) {
      for (int c = 0; c < 3; ++c) {
        sites_[c].resize(graph->size());
        normals_[c].resize(graph->size());
        for (std::size_t i = 0; i < graph->size(); ++i) {
          sites_[c][i] = graph->sites[i].position[c];
          normals_[c][i] = graph->normals[i][c];
        }
      }
    }
  }

  void react(const ReactRow& row) override {
    const auto n = static_cast<std::size_t>(row.width);
    if (scratch_.size() < n * 6) scratch_.resize(n * 6);
    float* x = scratch_.data();
    float* y = x + n;
    float* r[4] = {y + n, y + 2 * n, y + 3 * n, y + 4 * n};
    vm::ShadingBatch batch;
    batch.count = n;
    if (domain_.is_grid()) {
      std::fill_n(y, n,
                  1.0f - (static_cast<float>(row.row) + 0.5f) / static_cast<float>(domain_.height()));
      batch.P[0] = batch.uv[0] = x;
      batch.P[1] = batch.uv[1] = y;
    } else {
      for (int c = 0; c < 3; ++c) {
        batch.P[c] = sites_[c].data() + row.first;
        batch.N[c] = normals_[c].data() + row.first;
      }
    }
    for (int s = 0; s < count_; ++s) batch.C[s] = row.mid[s];
    vm::OutputBatch out;
    for (int c = 0; c < 4; ++c) out.color[c] = r[c];
    evaluator_.set_time(row.time);
    evaluator_.run(batch, out);
    const float dt = row.dt;
    for (int s = 0; s < count_; ++s) {
      const float* __restrict c = row.mid[s];
      const float* __restrict lap = row.lap[s];
      const float* __restrict rate = r[s];
      float* __restrict o = row.out[s];
      const float b = decay_[static_cast<std::size_t>(s)];
      for (std::size_t i = 0; i < n; ++i) o[i] = c[i] + dt * (lap[i] - b * c[i] + rate[i]);
    }
  }

 private:
  texture::Evaluator evaluator_;
  std::array<float, 4> decay_;
  int count_;
  Domain domain_;
  std::size_t width_;
  std::vector<float> scratch_;
  std::vector<float> sites_[3], normals_[3];
};

std::vector<Param> general_params() {
  std::vector<Param> p = {{"count", 2.0f, "number of chemicals (1-4): a, b, c, d"}};
  for (const char* n : kNames) p.push_back({std::string("D") + n, 0.1f, std::string("a^2, the diffusion rate of ") + n});
  for (const char* n : kNames) p.push_back({std::string("b") + n, 0.0f, std::string("b, the decay rate of ") + n});
  for (const char* n : kNames) p.push_back({std::string(n) + "0", 1.0f, std::string("starting value of ") + n});
  for (const char* n : kNames)
    p.push_back({std::string(n) + "1", 0.5f,
                 std::string("value of ") + n + " where --init spot or an image disturbs the start"});
  p.push_back({"noise", 0.01f, "random start: each value times 1 +- noise"});
  p.push_back({"h", 1.0f, "grid spacing"});
  return p;
}

class GeneralModel final : public Model {
 public:
  explicit GeneralModel(std::shared_ptr<const texture::Texture> reaction)
      : Model({"a", "b", "c", "d"}, general_params()), texture_(std::move(reaction)),
        uniforms_(texture_->executable()) {
    set_species({"a", "b"});
  }

  std::string name() const override { return "general"; }

  void set(const std::string& name, float value) override {
    if (name == "count") {
      if (value != std::floor(value) || value < 1.0f || value > 4.0f)
        throw SettingError("param", "count=" + std::to_string(value),
                           ": the general model has 1 to 4 chemicals");
      set_species(std::vector<std::string>(kNames, kNames + static_cast<int>(value)));
    }
    for (const Param& p : params())
      if (p.name == name) return Model::set(name, value);
    for (const ir::Parameter& p : texture_->program().params) {
      if (p.name == name) {
        if (p.regs.size() != 1)
          throw SettingError("param", name, ": the uniform is a " + p.type +
                          "; only float uniforms can be set with --param");
        uniforms_.set(name, {static_cast<double>(value)});
        return;
      }
    }
    Model::set(name, value);  // the error, listing the model's parameters
  }

  std::vector<float> diffusion() const override {
    std::vector<float> rates;
    for (const std::string& s : species()) rates.push_back(get("D" + s));
    return rates;
  }
  int default_steps(const Domain&) const override { return 5000; }
  std::string display_species() const override { return "a"; }

  Grid initial_state(const Domain& domain, const InitialState& init,
                     std::uint64_t seed) const override {
    Grid grid(domain.width(), domain.height(), species());
    const std::vector<float> weight = domain.disturbance(init);
    SplitMix64 random(mix64(seed ^ 0x67656e6572616c31ull));  // "general1"
    const float noise = get("noise");
    for (std::size_t s = 0; s < species().size(); ++s) {
      const float start = get(species()[s] + "0"), disturbed = get(species()[s] + "1");
      for (std::size_t i = 0; i < grid.cell_count(); ++i) {
        const float base = start + weight[i] * (disturbed - start);
        grid.planes[s][i] = base * (1.0f + noise * (2.0f * random.uniform() - 1.0f));
      }
    }
    return grid;
  }

  std::unique_ptr<RowReaction> reaction(const Domain& domain) const override {
    std::array<float, 4> decay{};
    for (std::size_t s = 0; s < species().size(); ++s) decay[s] = get("b" + species()[s]);
    return std::make_unique<PtlReaction>(*texture_, uniforms_, decay,
                                         static_cast<int>(species().size()), domain);
  }

 private:
  std::shared_ptr<const texture::Texture> texture_;
  vm::ParameterValues uniforms_;
};

}  // namespace

std::string reaction_program(const std::string& expression) {
  return "in vec4 C; in vec3 P; in float time; void main() { gl_FragColor = vec4(\n" +
         expression + "); }\n";
}

std::unique_ptr<Model> make_general_model(std::shared_ptr<const texture::Texture> reaction) {
  return std::make_unique<GeneralModel>(std::move(reaction));
}

}  // namespace proctex::rd
