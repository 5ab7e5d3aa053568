#include "proctex/rd/models.h"

#include "proctex/base/error.h"
#include "proctex/rd/ptl_model.h"

namespace proctex::rd {

const std::vector<std::string>& model_names() {
  static const std::vector<std::string> names = {"turing", "meinhardt", "gray-scott", "general"};
  return names;
}

std::unique_ptr<Model> make_model(const std::string& name,
                                  std::shared_ptr<const texture::Texture> reaction) {
  if (name == "general") {
    if (!reaction)
      throw SettingError("model", "general", ": give its reaction term as --reaction FILE.ptl");
    return make_general_model(std::move(reaction));
  }
  if (reaction)
    throw SettingError("reaction", "", ": only the general model takes a PTL reaction term (this is " +
                    name + ")");
  if (name == "turing") return make_turing_model();
  if (name == "meinhardt") return make_meinhardt_model();
  if (name == "gray-scott") return make_gray_scott_model();
  std::string known;
  for (const std::string& n : model_names()) known += (known.empty() ? "" : ", ") + n;
  throw SettingError("model", name, ": unknown model (known: " + known + ")");
}

const std::vector<Preset>& presets(const std::string& model) {
  static const std::vector<Preset> none;
  return model == "gray-scott" ? gray_scott_presets() : none;
}

void apply_preset(Model& model, const std::string& preset) {
  const std::vector<Preset>& known = presets(model.name());
  for (const Preset& p : known) {
    if (p.name != preset) continue;
    for (const auto& [name, value] : p.values) model.set(name, value);
    return;
  }
  if (known.empty())
    throw SettingError("preset", preset, ": the " + model.name() + " model has no presets");
  std::string names;
  for (const Preset& p : known) names += (names.empty() ? "" : ", ") + p.name;
  throw SettingError("preset", preset, ": unknown preset for " + model.name() + " (known: " +
                  names + ")");
}

}  // namespace proctex::rd
