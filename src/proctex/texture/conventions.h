#pragma once
// The uniforms that the tools people write shaders in bind by themselves: glslCanvas and The Book
// of Shaders (u_resolution, u_time, u_delta, u_mouse, u_date) and Shadertoy (iResolution, iTime,
// iTimeDelta, iFrame, iFrameRate, iMouse, iDate, iSampleRate, iChannelTime,
// iChannelResolution). A texture that declares one of them with its tool's type and without a
// value gets it bound from the frame being made, so a pasted shader runs as in its tool; a
// declared value, or a --set, wins. The table with the values is in docs/ptl.md.
#include <array>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "proctex/vm/parameter_values.h"

namespace proctex::texture {

// What a frame is: its size in pixels, time and number, and the mouse.
struct FrameInputs {
  int width = 0, height = 0;
  float time = 0.0f;        // seconds
  float time_delta = 0.0f;  // seconds since the previous frame (0: a still)
  int frame = 0;
  // Window pixels, origin at the bottom left, as the tools give them; nothing: no mouse (0).
  std::optional<std::array<float, 2>> mouse;
};

// Whether `name` is a convention's uniform (the editor shows no control for these).
bool is_convention_uniform(std::string_view name);

// Binds each convention uniform the program declares without a value, with the convention's
// type, to its value for `frame`. Those named in `keep` (set by the user) stay as they are.
void bind_conventions(vm::ParameterValues& values, const FrameInputs& frame,
                      std::span<const std::string> keep = {});

// After an image is bound to Shadertoy's iChannel0..3: the channel's entry of
// iChannelResolution, when the program declares it without a value, becomes (width, height, 1).
void bind_channel_resolution(vm::ParameterValues& values, std::string_view sampler);

}  // namespace proctex::texture
