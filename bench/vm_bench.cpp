// The VM's cost per lane and instruction: long chains of float ops on varying registers run by
// the batched executor (and, for scale, by the scalar reference), reported as the time per
// lane-instruction (the counter time/lane-instr). Single-threaded.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "proctex/ir/program.h"
#include "proctex/noise/noise_spec.h"
#include "proctex/vm/vm.h"

namespace {

using proctex::ir::Op;
using proctex::ir::Reg;
using proctex::ir::Type;

constexpr std::size_t kLanes = proctex::vm::kBatchLanes;

// `length` instructions alternating x = x + a and x = x * b over four independent chains, all
// on varying registers (a and b come from the inputs too).
proctex::ir::Program chain_program(int length) {
  proctex::ir::Program p;
  auto input = [&](const char* name, int c) {
    const Reg r = p.add_register(Type::Float);
    p.inputs.push_back({name, c, r});
    return r;
  };
  Reg x[4] = {input("P", 0), input("P", 1), input("P", 2), input("uv", 0)};
  const Reg a = input("N", 0), b = input("N", 1);
  for (int i = 0; i < length; ++i) {
    Reg& chain = x[i % 4];
    const Reg next = p.add_register(Type::Float);
    p.emit((i / 4) % 2 == 0 ? Op::FAdd : Op::FMul, {next}, {chain, (i / 4) % 2 == 0 ? a : b});
    chain = next;
  }
  p.outputs.push_back({"gl_FragColor", proctex::ir::OutputRole::Color, {x[0], x[1], x[2], x[3]}});
  return p;
}

struct Shading {
  std::vector<float> planes[8];
  std::vector<float> color[4];
  proctex::vm::ShadingBatch batch;
  proctex::vm::OutputBatch out;
  explicit Shading(std::size_t count) {
    std::mt19937 rng(1);
    std::uniform_real_distribution<float> u(0.9f, 1.1f);
    for (auto& plane : planes) {
      plane.resize(count);
      for (float& v : plane) v = u(rng);
    }
    batch.count = count;
    for (int c = 0; c < 3; ++c) batch.P[c] = planes[c].data();
    batch.uv[0] = planes[3].data();
    batch.N[0] = planes[4].data();
    batch.N[1] = planes[5].data();
    for (int c = 0; c < 4; ++c) {
      color[c].resize(count);
      out.color[c] = color[c].data();
    }
  }
};

// "time/lane-instr": seconds per lane and instruction, printed with an SI prefix (e.g.
// "70p" is 70 ps = 0.07 ns); in JSON output, seconds.
void report(benchmark::State& state, std::size_t lanes, int instructions) {
  const double lane_instructions =
      static_cast<double>(state.iterations()) * static_cast<double>(lanes) * instructions;
  state.counters["time/lane-instr"] = benchmark::Counter(
      lane_instructions, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// Arg: chain length (instructions per lane).
template <typename Executor>
void run_chain(benchmark::State& state, std::size_t lanes) {
  const int length = static_cast<int>(state.range(0));
  const proctex::vm::Executable exe(chain_program(length));
  const proctex::vm::ParameterValues params(exe);
  Executor executor(exe, params);
  Shading shading(lanes);
  for (auto _ : state) {
    executor.run(shading.batch, shading.out);
    benchmark::DoNotOptimize(shading.color[0].data());
  }
  report(state, lanes, length);
}

void BM_vm_batch_chain(benchmark::State& state) {
  run_chain<proctex::vm::BatchExecutor>(state, kLanes);
}
BENCHMARK(BM_vm_batch_chain)->Arg(64)->Arg(1024);

// Many chunks per call: the executor's per-chunk overhead (inputs in, outputs out) included.
void BM_vm_batch_chain_4096_lanes(benchmark::State& state) {
  run_chain<proctex::vm::BatchExecutor>(state, 16 * kLanes);
}
BENCHMARK(BM_vm_batch_chain_4096_lanes)->Arg(1024);

void BM_vm_scalar_chain(benchmark::State& state) {
  run_chain<proctex::vm::ScalarExecutor>(state, kLanes);
}
BENCHMARK(BM_vm_scalar_chain)->Arg(1024);

// A noise call through the VM (3D gradient noise of P, varying coordinates, uniform config):
// the executor's overhead around the noise library's batched kernel. Mpoints/s as noise_bench.
void BM_vm_batch_noise(benchmark::State& state) {
  proctex::ir::Program p;
  std::vector<Reg> src;
  for (int c = 0; c < 3; ++c) {
    src.push_back(p.add_register(Type::Float));
    p.inputs.push_back({"P", c, src.back()});
  }
  const proctex::noise::NoiseSpec defaults;
  src.push_back(p.add_register(Type::Int));
  p.emit(Op::Const, {src.back()}, {}, 0);
  for (float v : {defaults.fractal.octaves, defaults.fractal.lacunarity, defaults.fractal.gain,
                  defaults.fractal.offset, defaults.fractal.ridge_gain,
                  defaults.basis.gradient_weight, defaults.basis.jitter, defaults.warp.amplitude,
                  defaults.warp.frequency}) {
    src.push_back(p.add_register(Type::Float));
    p.emit(Op::Const, {src.back()}, {}, proctex::ir::float_bits(v));
  }
  for (std::size_t i = 3; i < src.size(); ++i) p.regs[src[i]].uniform = true;
  p.noise_sites.push_back({});
  const Reg value = p.add_register(Type::Float);
  p.emit(Op::Noise, {value}, src, 0);
  p.outputs.push_back({"gl_FragColor", proctex::ir::OutputRole::Color, {value, value, value}});
  const proctex::vm::Executable exe(std::move(p));
  const proctex::vm::ParameterValues params(exe);
  proctex::vm::BatchExecutor executor(exe, params);
  const std::size_t lanes = 1 << 16;
  Shading shading(lanes);
  for (auto& plane : shading.planes)
    for (float& v : plane) v = (v - 1.0f) * 1000.0f;
  for (auto _ : state) {
    executor.run(shading.batch, shading.out);
    benchmark::DoNotOptimize(shading.color[0].data());
  }
  state.counters["Mpoints/s"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * static_cast<double>(lanes) / 1e6,
      benchmark::Counter::kIsRate);
}
BENCHMARK(BM_vm_batch_noise);

}  // namespace

BENCHMARK_MAIN();
