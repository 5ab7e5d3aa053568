#pragma once
// Catmull-Rom splines through knots, over scalars and colours: Ebert et al.'s spline(), the
// basis of colour maps such as the seed's wood and marble colour tables. x in [0, 1] maps onto
// the knots' interior spans (the first and last knot only shape the ends); the curve passes
// through knots 1 .. n-2.
#include <array>
#include <cstddef>
#include <span>

namespace proctex::noise {

using Colour = std::array<float, 3>;

// Throws UserError when fewer than 4 knots are given.
float spline(float x, std::span<const float> knots);
Colour spline(float x, std::span<const Colour> knots);

// Batched: out[i] = spline(x[i], knots).
void spline(const float* x, std::size_t count, std::span<const float> knots, float* out);
void spline(const float* x, std::size_t count, std::span<const Colour> knots, float* r, float* g,
            float* b);

}  // namespace proctex::noise
