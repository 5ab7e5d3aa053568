#include "proctex/noise/noise.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "proctex/base/cpu.h"
#include "proctex/base/error.h"
#include "proctex/base/hash.h"
#include "proctex/base/parallel.h"
#include "proctex/noise/detail/evaluate_point.h"
#include "proctex/noise/detail/kernels.h"
#include "proctex/noise/detail/noise_impl.h"

namespace proctex::noise {
namespace {

using detail::BasisParams;
using detail::NoiseImpl;

[[noreturn]] void invalid(const std::string& what) { throw UserError(what); }

bool is_integer(float x) { return std::isfinite(x) && std::floor(x) == x; }

void validate(const NoiseSpec& spec, int dims) {
  const BasisSpec& b = spec.basis;
  const FractalSpec& f = spec.fractal;
  if (dims < 1 || dims > 4) invalid("dims " + std::to_string(dims) + ": must be 1, 2, 3 or 4");
  const bool periodic = b.period[0] || b.period[1] || b.period[2] || b.period[3];
  if (b.basis == Basis::Simplex && dims < 2) invalid("simplex noise needs 2 to 4 dimensions");
  if (b.basis == Basis::Simplex && periodic && dims == 4) {
    invalid("periodic (tileable) simplex noise is 2D or 3D only");
  }
  for (int a = 0; a < 4; ++a) {
    if (b.period[a] < 0 || b.period[a] > (1 << 20)) {
      invalid("period " + std::to_string(b.period[a]) + ": must be between 0 and 1048576");
    }
  }
  if (!(b.jitter >= 0.0f && b.jitter <= 1.0f)) invalid("jitter must be in [0, 1]");
  if (!(b.gradient_weight >= 0.0f && b.gradient_weight <= 1.0f)) {
    invalid("gradient weight must be in [0, 1]");
  }
  if (f.kind != Fractal::None) {
    if (!(f.octaves > 0.0f && f.octaves <= detail::kMaxOctaves)) {
      invalid("octaves " + std::to_string(f.octaves) + ": must be in (0, 32]");
    }
    if (!(f.lacunarity > 0.0f && std::isfinite(f.lacunarity))) {
      invalid("lacunarity must be a positive number");
    }
    if (!std::isfinite(f.gain)) invalid("gain must be a finite number");
    if (!std::isfinite(f.offset) || !std::isfinite(f.ridge_gain)) {
      invalid("offset and ridge gain must be finite numbers");
    }
    if (periodic && !is_integer(f.lacunarity)) {
      invalid("a tileable fractal needs an integer lacunarity (e.g. 2), not " +
              std::to_string(f.lacunarity));
    }
    // The last octave's frequency and amplitude must stay finite, and a tile's last-octave
    // period must fit the lattice arithmetic.
    const double last = std::ceil(static_cast<double>(f.octaves)) - 1.0;
    const double top_frequency = std::pow(static_cast<double>(f.lacunarity), last);
    const double top_amplitude = std::pow(std::fabs(static_cast<double>(f.gain)), last);
    if (!(top_frequency < 1e30) || !(top_amplitude < 1e30)) {
      invalid("octaves " + std::to_string(f.octaves) + " with lacunarity " +
              std::to_string(f.lacunarity) + " and gain " + std::to_string(f.gain) +
              ": the last octave's frequency or amplitude overflows");
    }
    for (int a = 0; a < dims; ++a) {
      if (b.period[a] > 0 && static_cast<double>(b.period[a]) * top_frequency > (1 << 20)) {
        invalid("a tileable fractal's last octave would have period " +
                std::to_string(static_cast<double>(b.period[a]) * top_frequency) +
                " cells (over 1048576): use fewer octaves, a smaller lacunarity or frequency");
      }
    }
  }
  if (spec.warp.amplitude != 0.0f) {
    if (!std::isfinite(spec.warp.amplitude) || !std::isfinite(spec.warp.frequency)) {
      invalid("warp amplitude and frequency must be finite numbers");
    }
    for (int a = 0; a < dims && periodic; ++a) {
      if (b.period[a] && !is_integer(static_cast<float>(b.period[a]) * spec.warp.frequency)) {
        invalid("a tileable warp needs period * warp frequency to be an integer");
      }
    }
  }
}

// Simplex lattice periods must be multiples of 3 (simplex_periodic.h): period Q uses a lattice
// of 3 round(Q/3) cells scaled onto Q. An axis without a period gets 768, a multiple of both 3
// and the permutation's 256.
void set_simplex_periods(BasisParams& bp, const std::int64_t* periods, int dims) {
  for (int a = 0; a < 3; ++a) {
    const std::int64_t want = a < dims ? periods[a] : 0;
    const std::int64_t cells =
        want > 0 ? std::max<std::int64_t>(3, 3 * std::llround(static_cast<double>(want) / 3.0))
                 : 768;
    bp.simplex_period[a] = static_cast<std::int32_t>(cells);
    bp.simplex_scale[a] =
        want > 0 ? static_cast<float>(static_cast<double>(cells) / static_cast<double>(want)) : 1.0f;
  }
}

BasisParams make_basis(const BasisSpec& b, const Lattice* lattice, int dims) {
  BasisParams bp;
  bp.lattice = lattice;
  bp.periodic = b.period[0] || b.period[1] || b.period[2] || b.period[3];
  for (int a = 0; a < 4; ++a) {
    // An axis without a period wraps at the permutation's 256, exactly as non-periodic noise.
    bp.period[a] = (a < dims && b.period[a] > 0) ? b.period[a] : 256;
  }
  const std::int64_t periods[4] = {b.period[0], b.period[1], b.period[2], b.period[3]};
  set_simplex_periods(bp, periods, dims);
  bp.gradient_weight = b.gradient_weight;
  bp.cell = b.cell;
  bp.metric = b.metric;
  bp.jitter = b.jitter;
  return bp;
}

std::uint32_t warp_seed(std::uint32_t seed, int axis) {
  return static_cast<std::uint32_t>(mix64((static_cast<std::uint64_t>(seed) << 8) | 0x80u |
                                          static_cast<std::uint64_t>(axis)));
}

std::shared_ptr<const NoiseImpl> compile(const NoiseSpec& spec, int dims) {
  validate(spec, dims);
  auto impl = std::make_shared<NoiseImpl>();
  impl->spec = spec;
  impl->dims = dims;
  auto lattice = lattice_for_seed(spec.basis.seed);
  impl->keep_alive.push_back(lattice);
  impl->basis = make_basis(spec.basis, lattice.get(), dims);

  const FractalSpec& f = spec.fractal;
  if (f.kind != Fractal::None) {
    impl->whole_octaves = static_cast<int>(std::floor(f.octaves));
    impl->partial_octave = f.octaves - static_cast<float>(impl->whole_octaves);
    const int count = impl->whole_octaves + (impl->partial_octave > 0.0f ? 1 : 0);
    float amp = 1.0f, freq = 1.0f;
    std::int64_t period_scale = 1;
    for (int i = 0; i < count; ++i) {
      BasisParams bp = impl->basis;
      std::int64_t periods[4] = {0, 0, 0, 0};
      for (int a = 0; a < dims; ++a) {
        if (spec.basis.period[a] > 0) {
          periods[a] = spec.basis.period[a] * period_scale;  // validate() bounds this by 2^20
          bp.period[a] = static_cast<std::int32_t>(periods[a]);
        }
      }
      set_simplex_periods(bp, periods, dims);
      impl->octave.push_back(bp);
      const float weight = i < impl->whole_octaves ? 1.0f : impl->partial_octave;
      impl->factors.push_back({amp, freq, weight, f.offset, f.ridge_gain});
      amp *= f.gain;
      freq *= f.lacunarity;
      if (impl->basis.periodic) period_scale *= static_cast<std::int64_t>(f.lacunarity);
    }
  }

  impl->warped = spec.warp.amplitude != 0.0f;
  if (impl->warped) {
    for (int a = 0; a < dims; ++a) {
      auto wl = lattice_for_seed(warp_seed(spec.basis.seed, a));
      impl->keep_alive.push_back(wl);
      BasisSpec wb;
      wb.basis = Basis::Gradient;
      for (int b = 0; b < dims; ++b) {
        wb.period[b] = spec.basis.period[b] > 0
                           ? static_cast<std::int32_t>(std::lround(
                                 static_cast<float>(spec.basis.period[b]) *
                                 std::fabs(spec.warp.frequency)))
                           : 0;
      }
      impl->warp[a] = make_basis(wb, wl.get(), dims);
    }
  }
  return impl;
}

detail::BatchKernel kernel_for(Isa isa) {
  switch (isa) {
    case Isa::Avx512:
      return detail::isa_avx512::evaluate;
    case Isa::Avx2:
      return detail::isa_avx2::evaluate;
    case Isa::Generic:
      break;
  }
  return detail::isa_generic::evaluate;
}

}  // namespace

Noise::Noise(const NoiseSpec& spec, int dims) : impl_(compile(spec, dims)) {}

int Noise::dims() const { return impl_->dims; }
const NoiseSpec& Noise::spec() const { return impl_->spec; }

float Noise::evaluate(const float* p, float* gradient) const {
  const NoiseImpl& impl = *impl_;
  switch (impl.dims) {
    case 1:
      return gradient ? detail::evaluate_point<1, true>(impl, p, gradient)
                      : detail::evaluate_point<1, false>(impl, p, nullptr);
    case 2:
      return gradient ? detail::evaluate_point<2, true>(impl, p, gradient)
                      : detail::evaluate_point<2, false>(impl, p, nullptr);
    case 3:
      return gradient ? detail::evaluate_point<3, true>(impl, p, gradient)
                      : detail::evaluate_point<3, false>(impl, p, nullptr);
    default:
      return gradient ? detail::evaluate_point<4, true>(impl, p, gradient)
                      : detail::evaluate_point<4, false>(impl, p, nullptr);
  }
}

void Noise::evaluate(std::size_t count, const float* const* coords, float* out,
                     float* const* gradient) const {
  kernel_for(active_isa())(*impl_, count, coords, out, gradient);
}

void Noise::evaluate_parallel(std::size_t count, const float* const* coords, float* out,
                              float* const* gradient, int threads) const {
  const int d = impl_->dims;
  parallel_for_chunks(count, 16 * detail::kBlock, threads, [&](std::size_t b, std::size_t e) {
    const float* c[4];
    float* g[4];
    for (int a = 0; a < d; ++a) {
      c[a] = coords[a] + b;
      if (gradient) g[a] = gradient[a] + b;
    }
    evaluate(e - b, c, out + b, gradient ? g : nullptr);
  });
}

float perlin_noise(float x, float y, float z) {
  static const Noise reference(NoiseSpec{}, 3);
  const float p[3] = {x, y, z};
  return reference.evaluate(p);
}

}  // namespace proctex::noise
