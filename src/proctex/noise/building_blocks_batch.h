#pragma once
// Batched building blocks: each applies its scalar namesake (building_blocks.h) element by
// element over arrays of `count` values, with identical results. Arguments keep the scalar
// order; every argument is an array.
#include <cstddef>

namespace proctex::noise::batch {

void mix(const float* a, const float* b, const float* t, float* out, std::size_t count);
void step(const float* edge, const float* x, float* out, std::size_t count);
void smoothstep(const float* e0, const float* e1, const float* x, float* out, std::size_t count);
void pulse(const float* a, const float* b, const float* x, float* out, std::size_t count);
void clamp(const float* x, const float* lo, const float* hi, float* out, std::size_t count);
void mod(const float* x, const float* a, float* out, std::size_t count);
void periodic_pulse(const float* a, const float* b, const float* period, const float* x,
                    float* out, std::size_t count);
void boxstep(const float* a, const float* b, const float* x, float* out, std::size_t count);
void bias(const float* b, const float* x, float* out, std::size_t count);
void gain(const float* g, const float* x, float* out, std::size_t count);
void gammacorrect(const float* gamma, const float* x, float* out, std::size_t count);
void filtered_step(const float* edge, const float* x, const float* w, float* out,
                   std::size_t count);
void filtered_pulse(const float* a, const float* b, const float* x, const float* w, float* out,
                    std::size_t count);
void filtered_periodic_pulse(const float* a, const float* b, const float* period, const float* x,
                             const float* w, float* out, std::size_t count);

}  // namespace proctex::noise::batch
