#include "proctex/noise/building_blocks_batch.h"

#include "proctex/noise/building_blocks.h"

namespace proctex::noise::batch {
namespace {

// out[i] = fn(args[i]...): one loop for every building block.
template <class Fn, class... Args>
void apply(Fn fn, float* __restrict out, std::size_t count, const Args*... args) {
  for (std::size_t i = 0; i < count; ++i) out[i] = fn(args[i]...);
}

}  // namespace

void mix(const float* a, const float* b, const float* t, float* out, std::size_t n) {
  apply(noise::mix, out, n, a, b, t);
}
void step(const float* edge, const float* x, float* out, std::size_t n) {
  apply(noise::step, out, n, edge, x);
}
void smoothstep(const float* e0, const float* e1, const float* x, float* out, std::size_t n) {
  apply(noise::smoothstep, out, n, e0, e1, x);
}
void pulse(const float* a, const float* b, const float* x, float* out, std::size_t n) {
  apply(noise::pulse, out, n, a, b, x);
}
void clamp(const float* x, const float* lo, const float* hi, float* out, std::size_t n) {
  apply(noise::clamp, out, n, x, lo, hi);
}
void mod(const float* x, const float* a, float* out, std::size_t n) {
  apply(noise::mod, out, n, x, a);
}
void periodic_pulse(const float* a, const float* b, const float* period, const float* x,
                    float* out, std::size_t n) {
  apply(noise::periodic_pulse, out, n, a, b, period, x);
}
void boxstep(const float* a, const float* b, const float* x, float* out, std::size_t n) {
  apply(noise::boxstep, out, n, a, b, x);
}
void bias(const float* b, const float* x, float* out, std::size_t n) {
  apply(noise::bias, out, n, b, x);
}
void gain(const float* g, const float* x, float* out, std::size_t n) {
  apply(noise::gain, out, n, g, x);
}
void gammacorrect(const float* gamma, const float* x, float* out, std::size_t n) {
  apply(noise::gammacorrect, out, n, gamma, x);
}
void filtered_step(const float* edge, const float* x, const float* w, float* out, std::size_t n) {
  apply(noise::filtered_step, out, n, edge, x, w);
}
void filtered_pulse(const float* a, const float* b, const float* x, const float* w, float* out,
                    std::size_t n) {
  apply(noise::filtered_pulse, out, n, a, b, x, w);
}
void filtered_periodic_pulse(const float* a, const float* b, const float* period, const float* x,
                             const float* w, float* out, std::size_t n) {
  apply(noise::filtered_periodic_pulse, out, n, a, b, period, x, w);
}

}  // namespace proctex::noise::batch
