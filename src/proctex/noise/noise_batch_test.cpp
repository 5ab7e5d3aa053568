// The batched kernels (detail/evaluate_block.h, compiled once per instruction set) must give
// exactly the bits of the scalar reference (detail/evaluate_point.h), values and gradients, on
// every instruction set this CPU supports: that is the library's promise (noise.h), and what
// makes an image independent of the machine and of how its pixels are split into batches.
// Counts around the 256-point block (and the 64-point AVX-512 sub-blocks) exercise the
// partial blocks; evaluate_parallel must not depend on the thread count.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <ostream>
#include <random>
#include <string>
#include <vector>

#include "proctex/base/cpu.h"
#include "proctex/noise/noise.h"
#include "proctex/noise/noise_test_cases.h"

namespace proctex::noise {
namespace {

using test_cases::Case;
using test_cases::dims_name;
using test_cases::name_of;

std::vector<Case> all_cases() {
  std::vector<Case> cases;
  const std::array<std::int32_t, 4> period{3, 5, 300, 7};  // odd, and beyond the 256 wrap
  for (Basis basis : {Basis::White, Basis::Value, Basis::ValueLinear, Basis::Gradient,
                      Basis::ValueGradient}) {
    for (int dims = 1; dims <= 4; ++dims) {
      for (bool periodic : {false, true}) {
        NoiseSpec spec;
        spec.basis.basis = basis;
        spec.basis.seed = 21;
        if (periodic) spec.basis.period = period;
        cases.push_back({name_of(basis) + dims_name(dims) + (periodic ? "Periodic" : ""),
                         spec, dims});
      }
    }
  }
  for (int dims = 2; dims <= 4; ++dims) {
    NoiseSpec spec;
    spec.basis.basis = Basis::Simplex;
    cases.push_back({"Simplex" + dims_name(dims), spec, dims});
  }
  for (int dims = 2; dims <= 3; ++dims) {
    NoiseSpec spec;
    spec.basis.basis = Basis::Simplex;
    spec.basis.period = {5, 4, 7, 0};  // lattice scales 6/5, 3/4, 6/7
    cases.push_back({"Simplex" + dims_name(dims) + "Periodic", spec, dims});
  }
  // Seed 0 3D gradient noise is the reference noise; batches of it get their own fast paths.
  cases.push_back({"Gradient3DSeed0", NoiseSpec{}, 3});
  for (CellReturn cell : test_cases::kCellReturns) {
    for (Metric metric : test_cases::kMetrics) {
      for (int dims = 1; dims <= 4; ++dims) {
        for (bool periodic : {false, true}) {
          NoiseSpec spec = test_cases::cellular_spec(cell, metric);
          spec.basis.jitter = dims == 2 ? 0.7f : 1.0f;
          if (periodic) spec.basis.period = period;
          cases.push_back({test_cases::cellular_case_name(cell, metric, dims) +
                               (periodic ? "Periodic" : ""),
                           spec, dims});
        }
      }
    }
  }
  for (Fractal kind : test_cases::kFractalKinds) {
    const char* kind_name = name_of(kind);
    for (Basis basis : {Basis::Gradient, Basis::Value, Basis::Simplex, Basis::Cellular}) {
      for (int dims = basis == Basis::Simplex ? 2 : 1; dims <= 4; ++dims) {
        NoiseSpec spec;
        spec.basis.basis = basis;
        spec.fractal.kind = kind;
        spec.fractal.octaves = 3.6f;  // fractional: the partial octave has its own weight
        cases.push_back(
            {std::string(kind_name) + std::string(basis_name(basis)) + dims_name(dims), spec,
             dims});
      }
    }
    NoiseSpec periodic;  // periodic fractal: lacunarity 2, periods doubling per octave
    periodic.basis.period = {4, 6, 8, 10};
    periodic.fractal = {kind, 3.6f, 2.0f};
    cases.push_back({std::string(kind_name) + "GradientPeriodic3D", periodic, 3});
  }
  for (int dims = 1; dims <= 4; ++dims) {
    NoiseSpec spec;
    spec.warp = {0.5f, 1.0f};
    cases.push_back({"WarpGradient" + dims_name(dims), spec, dims});
    spec.fractal = {Fractal::Fbm, 3.6f};
    cases.push_back({"WarpFbmGradient" + dims_name(dims), spec, dims});
    spec.basis.period = {4, 4, 4, 4};
    spec.fractal.lacunarity = 2.0f;
    cases.push_back({"WarpFbmGradientPeriodic" + dims_name(dims), spec, dims});
  }
  NoiseSpec warped_cellular;
  warped_cellular.basis.basis = Basis::Cellular;
  warped_cellular.warp = {0.5f, 1.0f};
  cases.push_back({"WarpCellular3D", warped_cellular, 3});
  return cases;
}

constexpr std::size_t kMaxCount = 1000;

// Random points mixed with the awkward ones: integers and halves (fraction 0 and 0.5),
// one ulp either side of an integer, negative zero, tiny and huge magnitudes.
std::vector<float> test_axis(std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> coord(-300.0f, 300.0f);
  std::uniform_int_distribution<int> pick(0, 9), integer(-600, 600);
  std::vector<float> axis(kMaxCount + 8);
  for (float& x : axis) {
    const float k = static_cast<float>(integer(rng));
    switch (pick(rng)) {
      case 0: x = k; break;
      case 1: x = k + 0.5f; break;
      case 2: x = std::nextafter(k, 1e9f); break;
      case 3: x = std::nextafter(k, -1e9f); break;
      case 4: x = coord(rng) * 3000.0f; break;  // up to ~1e6
      case 5: x = pick(rng) < 5 ? -0.0f : 1e-30f; break;
      default: x = coord(rng); break;
    }
  }
  return axis;
}

struct Reference {
  std::vector<float> value, grad[4];
};

std::string bits(float x) {
  std::uint32_t u;
  std::memcpy(&u, &x, 4);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.9g (0x%08x)", static_cast<double>(x), u);
  return buf;
}

// First index where two float arrays differ in their bits, or -1.
long first_difference(const float* a, const float* b, std::size_t n) {
  if (std::memcmp(a, b, n * sizeof(float)) == 0) return -1;
  for (std::size_t i = 0; i < n; ++i) {
    if (std::memcmp(a + i, b + i, sizeof(float)) != 0) return static_cast<long>(i);
  }
  return -1;
}

// The instruction sets this CPU runs, and a guard that puts back the one active before.
std::vector<Isa> supported_isas() {
  std::vector<Isa> isas;
  const Isa saved = active_isa();
  for (Isa isa : {Isa::Generic, Isa::Avx2, Isa::Avx512}) {
    if (set_active_isa(isa) == isa) isas.push_back(isa);
  }
  set_active_isa(saved);
  return isas;
}

struct IsaGuard {
  Isa saved = active_isa();
  ~IsaGuard() { set_active_isa(saved); }
};

class BatchMatchesScalar : public testing::TestWithParam<Case> {
 protected:
  void SetUp() override {
    for (int a = 0; a < 4; ++a) {
      axis_[a] = test_axis(static_cast<std::uint32_t>(31 + a));
      coords_[a] = axis_[a].data();
    }
  }
  std::vector<float> axis_[4];
  const float* coords_[4] = {};
};

TEST_P(BatchMatchesScalar, OnEveryInstructionSet) {
  const Case& c = GetParam();
  const Noise noise(c.spec, c.dims);
  const int d = c.dims;
  // The scalar reference, at offset 0 .. kMaxCount + 8 so that shifted batches can use it too.
  const std::size_t total = kMaxCount + 8;
  Reference ref;
  ref.value.resize(total);
  for (int a = 0; a < d; ++a) ref.grad[a].resize(total);
  for (std::size_t i = 0; i < total; ++i) {
    float p[4], g[4];
    for (int a = 0; a < d; ++a) p[a] = axis_[a][i];
    const float v = noise.evaluate(p);
    ref.value[i] = noise.evaluate(p, g);
    // Asking for the gradient must not change the value's bits.
    ASSERT_EQ(first_difference(&v, &ref.value[i], 1), -1) << "point " << i;
    for (int a = 0; a < d; ++a) ref.grad[a][i] = g[a];
  }
  IsaGuard guard;
  const std::size_t counts[] = {0, 1, 7, 63, 64, 65, 255, 256, 257, 1000};
  for (Isa isa : supported_isas()) {
    ASSERT_EQ(set_active_isa(isa), isa);
    for (std::size_t count : counts) {
      // Offset 3 starts the batch off the arrays' alignment and off the reference's index 0.
      for (std::size_t offset : {std::size_t{0}, std::size_t{3}}) {
        SCOPED_TRACE(testing::Message() << isa_name(isa) << ", " << count << " points from "
                                        << offset);
        const float* in[4];
        for (int a = 0; a < d; ++a) in[a] = coords_[a] + offset;
        std::vector<float> out(count + 1, 12345.0f), out_g(count + 1, 12345.0f);
        std::vector<float> grad[4];
        float* gp[4] = {};
        for (int a = 0; a < d; ++a) {
          grad[a].assign(count + 1, 12345.0f);
          gp[a] = grad[a].data();
        }
        noise.evaluate(count, in, out.data());
        noise.evaluate(count, in, out_g.data(), gp);
        for (const auto* v : {&out, &out_g}) {
          const long i = first_difference(v->data(), ref.value.data() + offset, count);
          ASSERT_EQ(i, -1) << "value at point " << offset + static_cast<std::size_t>(i) << ": "
                           << bits((*v)[static_cast<std::size_t>(i)]) << " batched, "
                           << bits(ref.value[offset + static_cast<std::size_t>(i)])
                           << " scalar" << (v == &out ? "" : " (with gradient)");
          EXPECT_EQ((*v)[count], 12345.0f) << "wrote past the end";
        }
        for (int a = 0; a < d; ++a) {
          const long i = first_difference(grad[a].data(), ref.grad[a].data() + offset, count);
          ASSERT_EQ(i, -1) << "gradient " << a << " at point "
                           << offset + static_cast<std::size_t>(i) << ": "
                           << bits(grad[a][static_cast<std::size_t>(i)]) << " batched, "
                           << bits(ref.grad[a][offset + static_cast<std::size_t>(i)]) << " scalar";
          EXPECT_EQ(grad[a][count], 12345.0f) << "wrote past the end";
        }
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Noises, BatchMatchesScalar, testing::ValuesIn(all_cases()),
                         [](const testing::TestParamInfo<Case>& param) {
                           return param.param.name;
                         });

TEST(BatchIsas, RestoresTheActiveInstructionSet) {
  const Isa before = active_isa();
  const auto isas = supported_isas();
  EXPECT_EQ(active_isa(), before);
  ASSERT_FALSE(isas.empty());
  EXPECT_EQ(isas.front(), Isa::Generic);
  std::string names;
  for (Isa isa : isas) names += std::string(isa_name(isa)) + " ";
  RecordProperty("instruction_sets", names);
  std::printf("[ isa ] batched kernels tested on: %s(detected: %s)\n", names.c_str(),
              std::string(isa_name(detect_isa())).c_str());
}

// Splitting the points over threads changes nothing: 1, 2 and 4 threads give the bits of one
// plain batched call, values and gradients.
TEST(EvaluateParallel, SameBitsWithAnyThreadCount) {
  constexpr std::size_t kCount = 3 * 4096 + 77;  // 4096-point chunks and a ragged end
  std::vector<float> axis[4];
  const float* coords[4];
  std::mt19937 rng(41);
  std::uniform_real_distribution<float> coord(-100.0f, 100.0f);
  for (int a = 0; a < 4; ++a) {
    axis[a].resize(kCount);
    for (float& x : axis[a]) x = coord(rng);
    coords[a] = axis[a].data();
  }
  NoiseSpec fbm, cellular, warped;
  fbm.fractal = {Fractal::Fbm, 4.5f};
  cellular.basis.basis = Basis::Cellular;
  cellular.basis.cell = CellReturn::F2MinusF1;
  warped.basis.basis = Basis::Simplex;
  warped.warp = {0.5f, 1.0f};
  for (const NoiseSpec& spec : {NoiseSpec{}, fbm, cellular, warped}) {
    for (int dims = 2; dims <= 4; ++dims) {
      const Noise noise(spec, dims);
      std::vector<float> base(kCount), base_g[4];
      float* bg[4] = {};
      for (int a = 0; a < dims; ++a) {
        base_g[a].resize(kCount);
        bg[a] = base_g[a].data();
      }
      noise.evaluate(kCount, coords, base.data(), bg);
      for (int threads : {1, 2, 4}) {
        SCOPED_TRACE(testing::Message() << basis_name(spec.basis.basis) << " "
                                        << fractal_name(spec.fractal.kind) << " " << dims
                                        << "D, " << threads << " threads");
        std::vector<float> out(kCount), out_plain(kCount), g[4];
        float* gp[4] = {};
        for (int a = 0; a < dims; ++a) {
          g[a].resize(kCount);
          gp[a] = g[a].data();
        }
        noise.evaluate_parallel(kCount, coords, out.data(), gp, threads);
        noise.evaluate_parallel(kCount, coords, out_plain.data(), nullptr, threads);
        EXPECT_EQ(first_difference(out.data(), base.data(), kCount), -1);
        EXPECT_EQ(first_difference(out_plain.data(), base.data(), kCount), -1);
        for (int a = 0; a < dims; ++a) {
          EXPECT_EQ(first_difference(g[a].data(), base_g[a].data(), kCount), -1);
        }
      }
    }
  }
}

}  // namespace
}  // namespace proctex::noise
