#pragma once
// GLSL ES 3.00 versions of proctex's CPU noise (src/proctex/noise/): the same integer hashing
// (exact) and the same float formulas in the same order as the scalar reference
// (noise/detail/evaluate_point.h and the headers it includes), so that a shader computes what a
// CPU bake computes up to float round-off (GPUs may fuse a*b+c, and GLSL ES allows a few ulps
// in division and sqrt).
//
// What the shader that includes Library::text() must have:
//   - `#version 300 es` (the library uses bit operations, floatBitsToInt/intBitsToFloat, const
//     arrays, dynamic indexing of vectors and arrays, and loops with run-time bounds);
//   - `precision highp float; precision highp int;` before the library text (the hashing needs
//     32-bit ints, the tables and lattice arithmetic 32-bit floats);
//   - none of the library's names (below) for its own definitions, in GLSL or as Library keys.
// No extensions are needed. The same text is also valid desktop GLSL 3.30 (`#version 330`;
// noise_glsl_test compiles every site both ways).
//
// Names. Every GLSL name the library emits starts with `ptl_`, followed by one of: noise_, perm_,
// value, feature, hash_, white, gradient, simplex, cellular, cell_search, CellSearch, Basis,
// make_basis, set_simplex_periods, octave, OctaveState, split_point, floor_mod, lerp, fade_,
// corner_, reduce_corners, wrap_, fold_index, distance_, metric_, warp_period. Library keys are
// these names (a key may hold several functions, e.g. ptl_metric_euclidean). Other ptl_ names
// (the emitter's ptl_color) are free, but a separate prefix is safer.
//
// The seed is a compile-time constant: a texture whose noise seed is a run-time (uniform) value
// cannot be emitted with this library. The domain warp's amplitude is a run-time value, so every
// site's function contains the warp (dims gradient noises over the seeds warp_seed(seed, axis))
// behind `if (warp_amplitude != 0.0)`, and its permutation tables.
//
// Layout of the emitted code. Internally every point, gradient and period is a vec4/ivec4 whose
// components past the site's dims are 0; the function add_noise_function returns converts
// from and to the site's VEC/IVEC. Functions that read a seed's tables are emitted per seed
// (suffix _s<seed>); the tables are const arrays ptl_perm_s<seed> (256 ints: Perlin's p, which
// the CPU stores doubled), ptl_value_s<seed> (256 floats) and ptl_feature<axis>_s<seed> (256
// floats per axis), each emitted once and only when a site needs it. The domain warp reads the
// permutations of the seeds warp_seed(seed, axis) of noise.cpp. Functions per dimension carry
// the dimension in their name (ptl_gradient3_s0), periodic variants "_periodic".
//
// Agreement, measured: Chromium's WebGL2 on SwiftShader (IEEE float, no fusing) reproduced the
// CPU's scalar reference bit for bit, values and analytic gradients, in 492 cases (2048 points
// each, some on lattice points, some at |x| up to 4e14): every basis, dims 1-4, seeds 0, 7 and
// others, all fractals with whole, fractional and below-1 octaves, warps, tileable noise with
// periods 1 to 2^19, every cellular return and metric (including the 5^D fallback search). On
// hardware GPUs expect float round-off (fused multiply-adds, GLSL ES's division and sqrt
// precision), and a rare different cell for white and cellular noise at a point within
// round-off of a cell boundary.
//
// Known differences from the CPU (none of them is reachable with sensible inputs):
//   - The config values arrive at run time, so nothing validates them as noise.cpp's validate()
//     does: octaves outside (0, 32], a jitter outside [0, 1], a non-integer lacunarity or warp
//     period for tileable noise, or a period above 2^20 give some value where the CPU refuses
//     the noise. The caller must validate (or clamp) uniform parameters itself.
//   - Periodic simplex noise derives its lattice scale period_lattice / period in float
//     division, which GLSL ES computes to within 2.5 ulp where the CPU rounds correctly; a
//     1-ulp scale difference moves the noise by about 1e-7 of its range.
//   - The CPU's periodic cell reduction is exact only for |coordinate| < 2^52 (double
//     arithmetic); the shader's is exact everywhere (integers for |x| < 2^31, exact float
//     subtraction beyond), so beyond 2^52 the two may pick different cells.
#include <cstdint>
#include <string>

#include "proctex/glsl/glsl_library.h"
#include "proctex/ir/program.h"

namespace proctex::glsl {

// Adds to `library` what evaluating one IR noise site with lattice seed `seed` needs, and returns
// the name of a GLSL function
//   float NAME(VEC p, float octaves, float lacunarity, float gain, float offset, float ridge_gain,
//              float gradient_weight, float jitter, float warp_amplitude, float warp_frequency,
//              IVEC period, out VEC grad)
// with VEC/IVEC float/int, vec2/ivec2, vec3/ivec3 or vec4/ivec4 for dims 1..4. The float
// arguments are the site's config operands (ir::NoiseConfig), with the meaning the VM gives them
// (vm/detail/noise_binding.cpp): a warp when warp_amplitude != 0, fractional octaves, ...
// `period` is ignored when !site.periodic (pass 0); a component 0 means that axis has no period.
// `grad` receives the analytic gradient whether or not site.gradient is set (a caller that does
// not read it lets the GLSL compiler remove that code). NAME depends on the site's static part
// and the seed only, so sites that differ only in `gradient` share a function.
// Throws proctex::UserError for a site the CPU noise rejects too: dims outside 1..4, simplex
// noise in 1D, periodic simplex noise in 4D.
std::string add_noise_function(const ir::NoiseSite& site, std::uint32_t seed, Library& library);

}  // namespace proctex::glsl
