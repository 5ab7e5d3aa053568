#include "proctex/rd/model.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "proctex/base/error.h"

namespace proctex::rd {

Model::Model(std::vector<std::string> species, std::vector<Param> params)
    : species_(std::move(species)), params_(std::move(params)) {}

void Model::set(const std::string& name, float value) {
  for (Param& p : params_) {
    if (p.name == name) {
      if (!std::isfinite(value))
        throw SettingError("param", name, ": the value must be a finite number");
      p.value = value;
      return;
    }
  }
  std::string known;
  for (const Param& p : params_) known += (known.empty() ? "" : ", ") + p.name;
  throw SettingError("param", name, ": the " + this->name() + " model has no parameter '" +
                  name + "' (its parameters: " + known + ")");
}

float Model::get(const std::string& name) const {
  for (const Param& p : params_)
    if (p.name == name) return p.value;
  return 0.0f;
}

std::vector<std::vector<float>> Model::cell_data(const Domain&, std::uint64_t) const { return {}; }

}  // namespace proctex::rd
