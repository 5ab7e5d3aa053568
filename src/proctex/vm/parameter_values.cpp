#include "proctex/vm/parameter_values.h"

#include <bit>
#include <cmath>

#include "proctex/base/error.h"

namespace proctex::vm {

ParameterValues::ParameterValues(const Executable& executable)
    : executable_(executable), textures_(executable.program().textures.size()) {
  reset();
}

void ParameterValues::set_texture(std::string_view name, std::shared_ptr<const TextureImage> image) {
  const auto& slots = executable_.program().textures;
  for (std::size_t i = 0; i < slots.size(); ++i)
    if (slots[i].name == name) {
      textures_[i] = std::move(image);
      return;
    }
  std::string known;
  for (const ir::TextureSlot& slot : slots) known += (known.empty() ? "" : ", ") + slot.name;
  throw UserError("'" + std::string(name) + "' is not an image texture (sampler2D) of the texture" +
                  (known.empty() ? std::string(" (it has none)") : "; its samplers: " + known));
}

void ParameterValues::check_textures_bound() const {
  const auto& slots = executable_.program().textures;
  for (std::size_t i = 0; i < slots.size(); ++i)
    if (!textures_[i])
      throw UserError("sampler2D '" + slots[i].name + "' (line " + std::to_string(slots[i].loc.line) +
                      ") has no image: give one with --set " + slots[i].name + "=IMAGE");
}

void ParameterValues::reset() {
  values_.clear();
  for (const ir::Parameter& param : executable_.program().params) values_.push_back(param.defaults);
}

std::size_t ParameterValues::index_of(std::string_view name) const {
  const auto& params = executable_.program().params;
  for (std::size_t i = 0; i < params.size(); ++i)
    if (params[i].name == name) return i;
  std::string known;
  for (const ir::Parameter& param : params) known += (known.empty() ? "" : ", ") + param.name;
  throw UserError("unknown parameter '" + std::string(name) + "'" +
                  (known.empty() ? std::string(" (the texture has none)")
                                 : "; parameters: " + known));
}

void ParameterValues::set_bits(std::string_view name, std::span<const std::uint32_t> bits) {
  const std::size_t index = index_of(name);
  const ir::Parameter& param = executable_.program().params[index];
  if (bits.size() != param.regs.size()) {
    throw UserError("parameter '" + param.name + "' (" + param.type + ") has " +
                    std::to_string(param.regs.size()) + " components, got " +
                    std::to_string(bits.size()));
  }
  values_[index].assign(bits.begin(), bits.end());
}

void ParameterValues::set(std::string_view name, std::span<const double> values) {
  const ir::Parameter& param = executable_.program().params[index_of(name)];
  std::vector<std::uint32_t> bits;
  for (std::size_t c = 0; c < values.size() && c < param.regs.size(); ++c) {
    const double v = values[c];
    auto reject = [&](const char* why) {
      throw UserError("parameter '" + param.name + "' (" + param.type + "): " +
                      std::to_string(v) + " " + why);
    };
    switch (executable_.program().regs[param.regs[c]].type) {
      case ir::Type::Float:
        bits.push_back(std::bit_cast<std::uint32_t>(static_cast<float>(v)));
        break;
      case ir::Type::Int:
        if (!(std::floor(v) == v && v >= -2147483648.0 && v <= 2147483647.0))
          reject("is not a 32-bit integer");
        bits.push_back(static_cast<std::uint32_t>(static_cast<std::int32_t>(v)));
        break;
      case ir::Type::Bool:
        if (v != 0.0 && v != 1.0) reject("is not a bool (0 or 1)");
        bits.push_back(v != 0.0 ? 1u : 0u);
        break;
    }
  }
  if (values.size() != param.regs.size()) bits.resize(values.size());  // reported by set_bits
  set_bits(name, bits);
}

std::span<const std::uint32_t> ParameterValues::bits(std::string_view name) const {
  return values_[index_of(name)];
}

}  // namespace proctex::vm
