#pragma once
// What a noise is: its basis, fractal sum and domain warp. A NoiseSpec is plain data; compile it
// into a Noise (noise.h) to evaluate it.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace proctex::noise {

enum class Basis {
  White,          // a random value per integer cell (piecewise constant), in [-1, 1]
  Value,          // random lattice values, cubic (smoothstep) interpolation, in [-1, 1]
  ValueLinear,    // random lattice values, (multi)linear interpolation, in [-1, 1]
  Gradient,       // Perlin's improved gradient noise; 3D is his reference, about [-1.036, 1.036]
  ValueGradient,  // (1 - w) * value + w * gradient, w = gradient_weight
  Simplex,        // Perlin's simplex noise (2D-4D), in [-1, 1]
  Cellular,       // Worley's cellular noise: distances to the nearest feature points
};

enum class CellReturn { F1, F2, F2MinusF1, CellId };
enum class Metric { Euclidean, Manhattan, Chebyshev };
enum class Fractal { None, Fbm, Turbulence, Ridged, Hybrid };

// The seed says: "in practice, don't use a round number like 2" for the frequency ratio between
// octaves. With exactly 2, the lattices of all octaves line up at the origin and along the axes
// (gradient noise is 0 at every lattice point of every octave), which shows as a visible grid.
// 1.92 is the value Musgrave uses in Texturing and Modeling.
inline constexpr float kDefaultLacunarity = 1.92f;

struct BasisSpec {
  Basis basis = Basis::Gradient;
  std::uint32_t seed = 0;
  // Lattice period per axis, in cells; 0 means not periodic. Periodic noise f satisfies
  // f(p + period_a * e_a) = f(p). Supported for white, value, value-linear, gradient,
  // value-gradient and cellular noise in 1D-4D, and for simplex noise in 2D and 3D (there the
  // period is exact but the lattice is scaled by 0.75x to 1.5x (3x for a period of 1) to a multiple of 3 cells per
  // period, see detail/simplex_periodic.h).
  std::array<std::int32_t, 4> period{0, 0, 0, 0};
  float gradient_weight = 0.5f;  // ValueGradient only, in [0, 1]
  CellReturn cell = CellReturn::F1;
  Metric metric = Metric::Euclidean;
  float jitter = 1.0f;  // Cellular: 0 puts feature points at cell centres, 1 anywhere in the cell
};

struct FractalSpec {
  Fractal kind = Fractal::None;
  float octaves = 6.0f;  // may be fractional: the last octave is weighted by the fraction
  float lacunarity = kDefaultLacunarity;
  float gain = 0.5f;     // amplitude ratio between octaves
  float offset = 1.0f;   // ridged and hybrid multifractals (Musgrave)
  float ridge_gain = 2.0f;  // ridged: how strongly one octave's ridges weight the next

  // The seed's roughness beta, f(s) = sum 2^(-i beta) n(2^i s): amplitude falls by
  // lacunarity^(-beta) per octave.
  static float gain_for_roughness(float beta, float lacunarity);
};

struct WarpSpec {
  float amplitude = 0.0f;  // 0: no warp. Otherwise p -> p + amplitude * vector_noise(p * frequency)
  float frequency = 1.0f;
};

struct NoiseSpec {
  BasisSpec basis;
  FractalSpec fractal;
  WarpSpec warp;
};

std::string_view basis_name(Basis basis);
std::optional<Basis> parse_basis(std::string_view name);
std::string_view fractal_name(Fractal fractal);
std::optional<Fractal> parse_fractal(std::string_view name);
std::optional<CellReturn> parse_cell_return(std::string_view name);
std::optional<Metric> parse_metric(std::string_view name);

}  // namespace proctex::noise
