#include "proctex/texture/conventions.h"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <vector>

#include "proctex/ir/conventions.h"

namespace proctex::texture {

namespace {

// The convention's components for this frame.
std::vector<double> value_of(std::string_view name, const FrameInputs& f) {
  const double w = f.width, h = f.height, t = f.time, dt = f.time_delta;
  const double mx = f.mouse ? (*f.mouse)[0] : 0.0, my = f.mouse ? (*f.mouse)[1] : 0.0;
  // The date is the epoch day with the time as the seconds since midnight: a clock shader shows
  // --time, and a bake does not depend on when it ran.
  const std::vector<double> date = {1970.0, 0.0, 1.0, t};
  if (name == "u_resolution") return {w, h};
  if (name == "u_time" || name == "iTime") return {t};
  if (name == "u_delta" || name == "iTimeDelta") return {dt};
  if (name == "u_mouse") return {mx, my};
  if (name == "u_date" || name == "iDate") return date;
  if (name == "iResolution") return {w, h, 1.0};
  if (name == "iFrame") return {static_cast<double>(f.frame)};
  if (name == "iFrameRate") return {dt > 0.0 ? 1.0 / dt : 60.0};
  // Shadertoy: xy where the button is down, zw where it was pressed; held at --mouse.
  if (name == "iMouse") return {mx, my, mx, my};
  if (name == "iSampleRate") return {44100.0};
  if (name == "iChannelTime") return {t, t, t, t};
  return std::vector<double>(12, 0.0);  // iChannelResolution: bind_channel_resolution fills it
}

}  // namespace

bool is_convention_uniform(std::string_view name) { return ir::find_convention_uniform(name) != nullptr; }

void bind_conventions(vm::ParameterValues& values, const FrameInputs& frame, std::span<const std::string> keep) {
  for (const ir::Parameter& param : values.executable().program().params) {
    if (!ir::bound_convention(param) || std::find(keep.begin(), keep.end(), param.name) != keep.end()) continue;
    values.set(param.name, value_of(param.name, frame));
    if (param.name == "iChannelResolution")  // the images already bound
      for (const char* channel : {"iChannel0", "iChannel1", "iChannel2", "iChannel3"}) bind_channel_resolution(values, channel);
  }
}

void bind_channel_resolution(vm::ParameterValues& values, std::string_view sampler) {
  if (sampler.size() != 9 || sampler.substr(0, 8) != "iChannel" || sampler[8] < '0' || sampler[8] > '3') return;
  const ir::Program& program = values.executable().program();
  const auto parameter = std::find_if(program.params.begin(), program.params.end(),
                                      [](const ir::Parameter& p) { return p.name == "iChannelResolution"; });
  const auto slot = std::find_if(program.textures.begin(), program.textures.end(),
                                 [&](const ir::TextureSlot& t) { return t.name == sampler; });
  if (parameter == program.params.end() || !ir::bound_convention(*parameter) || slot == program.textures.end()) return;
  const auto& image = values.textures()[static_cast<std::size_t>(slot - program.textures.begin())];
  if (!image) return;
  const std::span<const std::uint32_t> bits = values.bits("iChannelResolution");
  std::vector<std::uint32_t> updated(bits.begin(), bits.end());
  const std::size_t at = static_cast<std::size_t>(sampler[8] - '0') * 3;
  const float resolution[3] = {static_cast<float>(image->levels[0].width), static_cast<float>(image->levels[0].height), 1.0f};
  for (std::size_t k = 0; k < 3; ++k) updated[at + k] = std::bit_cast<std::uint32_t>(resolution[k]);
  values.set_bits("iChannelResolution", updated);
}

}  // namespace proctex::texture
