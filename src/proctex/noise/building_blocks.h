#pragma once
// The procedural-texture building blocks of the seed lecture and of Ebert et al., "Texturing and
// Modeling: A Procedural Approach" (ch. 2): mix, step, smoothstep, pulse, clamp, mod, periodic
// pulse, boxstep, bias, gain, gammacorrect, and box-filtered step and pulse for anti-aliasing.
// Scalar versions here; batched versions over arrays in building_blocks_batch.h.
#include <algorithm>
#include <cmath>

namespace proctex::noise {

// GLSL mix: a (1 - t) + b t.
inline float mix(float a, float b, float t) { return a * (1.0f - t) + b * t; }
// 0 for x < edge, else 1 (GLSL argument order).
inline float step(float edge, float x) { return x < edge ? 0.0f : 1.0f; }
inline float clamp(float x, float lo, float hi) { return std::min(std::max(x, lo), hi); }
// Hermite 3t^2 - 2t^3 of t = clamp((x - e0) / (e1 - e0), 0, 1).
inline float smoothstep(float e0, float e1, float x) {
  const float t = clamp((x - e0) / (e1 - e0), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}
// 1 on [a, b), else 0: step(a, x) - step(b, x).
inline float pulse(float a, float b, float x) { return step(a, x) - step(b, x); }
// GLSL mod: x - a floor(x / a), the sign of a (not of x, unlike fmod).
inline float mod(float x, float a) { return x - a * std::floor(x / a); }
// The seed's periodic pulse, pulse(a, b, mod(x, period) / period): 1 on [a, b) of each period
// measured in fractions of the period.
inline float periodic_pulse(float a, float b, float period, float x) {
  return pulse(a, b, mod(x, period) / period);
}
// Linear ramp from 0 at a to 1 at b, clamped.
inline float boxstep(float a, float b, float x) { return clamp((x - a) / (b - a), 0.0f, 1.0f); }
// Perlin's bias: x^(log b / log 0.5); bias(b, 0.5) = b, for x in [0, 1].
inline float bias(float b, float x) { return std::pow(x, std::log(b) / std::log(0.5f)); }
// Perlin's gain: an S-curve through (0.5, 0.5) whose slope there grows with g; gain(0.5, x) = x.
inline float gain(float g, float x) {
  return x < 0.5f ? bias(1.0f - g, 2.0f * x) * 0.5f
                  : 1.0f - bias(1.0f - g, 2.0f - 2.0f * x) * 0.5f;
}
// x^(1 / gamma).
inline float gammacorrect(float gamma, float x) { return std::pow(x, 1.0f / gamma); }

// step(edge, x) averaged over a box of width w centred on x (w = fwidth of x for anti-aliasing).
inline float filtered_step(float edge, float x, float w) {
  if (!(w > 0.0f)) return step(edge, x);
  return clamp((x - edge) / w + 0.5f, 0.0f, 1.0f);
}
// pulse(a, b, x) averaged over a box of width w centred on x.
inline float filtered_pulse(float a, float b, float x, float w) {
  if (!(w > 0.0f)) return pulse(a, b, x);
  const float x0 = x - 0.5f * w, x1 = x + 0.5f * w;
  return std::max(0.0f, std::min(x1, b) - std::max(x0, a)) / w;
}
// periodic_pulse(a, b, period, x) averaged over a box of width w centred on x, through the
// pulse train's antiderivative F(u) = floor(u)(b - a) + clamp(fract(u), a, b) - a, with
// u = x / period and 0 <= a <= b <= 1 (Apodaca and Gritz, "Advanced RenderMan", 2000).
inline float filtered_periodic_pulse(float a, float b, float period, float x, float w) {
  if (!(w > 0.0f)) return periodic_pulse(a, b, period, x);
  auto integral = [a, b](float u) {
    const float whole = std::floor(u);
    return whole * (b - a) + clamp(u - whole, a, b) - a;
  };
  const float u0 = (x - 0.5f * w) / period, u1 = (x + 0.5f * w) / period;
  return (integral(u1) - integral(u0)) / (u1 - u0);
}

}  // namespace proctex::noise
