#include "proctex/vm/batch_executor.h"

#include <algorithm>
#include <bit>
#include <cstring>
#include <vector>

#include "proctex/noise/spline.h"
#include "proctex/vm/detail/batch_kernels.h"
#include "proctex/vm/detail/decoded.h"
#include "proctex/vm/detail/loop_budget.h"
#include "proctex/vm/detail/noise_binding.h"
#include "proctex/vm/detail/scalar_ops.h"
#include "proctex/vm/detail/shading_io.h"
#include "proctex/vm/detail/texture_lookup.h"

namespace proctex::vm {

using detail::Bits;
using detail::DecodedInstruction;
using detail::Exec;
using detail::kNoPlane;

struct BatchExecutor::State {
  Executable executable;  // a copy: shares the decoded program
  const detail::Decoded* d;
  const ParameterValues* parameters;
  ExecOptions options;

  std::vector<Bits> plane_storage;
  Bits* planes = nullptr;        // plane_count planes of kBatchLanes, 64-byte aligned
  std::vector<Bits> slots;       // per register: its value when it is uniform
  std::vector<const float*> field_arrays;  // per field slot: this run's values, or null
  // Per operand of the decoded code, for Lane instructions: the slot (uniform instruction) or
  // the plane (varying instruction) it reads or writes.
  std::vector<Bits*> operand;
  std::vector<std::uint64_t> loop_counters;
  detail::NoiseCache noise_cache;

  // Scratch for noise and spline calls (the libraries take float arrays).
  std::vector<float> scratch_in, scratch_out;
  std::vector<Bits> scratch_bits;
  std::vector<float> knots;
  std::vector<noise::Colour> colour_knots;
  std::vector<float> colour_out;

  bool quads = false;
  std::size_t n = 0;  // lanes in the current chunk

  State(const Executable& e, const ParameterValues& p, ExecOptions o);

  Bits* plane(ir::Reg r) { return planes + std::size_t{d->plane[r]} * kBatchLanes; }
  bool uniform(ir::Reg r) const { return d->uniform[r] != 0; }
  // A uniform register's new value, broadcast when some varying instruction reads its plane.
  void set_uniform(ir::Reg r, Bits value) {
    slots[r] = value;
    if (d->plane[r] != kNoPlane) detail::fill_plane(plane(r), value, n);
  }
  void broadcast_destinations(const DecodedInstruction& in) {
    const ir::Reg* dst = d->dst(in);
    for (std::uint32_t i = 0; i < in.dst_count; ++i)
      if (d->plane[dst[i]] != kNoPlane) detail::fill_plane(plane(dst[i]), slots[dst[i]], n);
  }

  void load(const ShadingBatch& batch, std::size_t offset);
  void execute();
  void run_derivative(const DecodedInstruction& in);
  void run_noise(const DecodedInstruction& in);
  void run_spline(const DecodedInstruction& in);
  void run_texture(const DecodedInstruction& in);
};

BatchExecutor::State::State(const Executable& e, const ParameterValues& p, ExecOptions o)
    : executable(e),
      d(&executable.decoded()),
      parameters(&p),
      options(o),
      slots(d->program.regs.size(), 0),
      loop_counters(d->loop_count, 0),
      noise_cache(d->noise_instructions),
      scratch_in(4 * kBatchLanes),
      scratch_out(5 * kBatchLanes) {
  constexpr std::size_t kAlign = 64 / sizeof(Bits);
  plane_storage.assign(std::size_t{d->plane_count} * kBatchLanes + kAlign, 0);
  const auto address = reinterpret_cast<std::uintptr_t>(plane_storage.data());
  planes = plane_storage.data() + ((64 - address % 64) % 64) / sizeof(Bits);

  operand.assign(d->operands.size(), nullptr);
  for (const DecodedInstruction& in : d->code) {
    if (in.exec != Exec::Lane) continue;
    for (std::uint32_t k = in.dst; k < in.src + in.src_count; ++k) {
      const ir::Reg r = d->operands[k];
      operand[k] = in.uniform ? &slots[r] : plane(r);
    }
  }
}

void BatchExecutor::State::load(const ShadingBatch& batch, std::size_t offset) {
  for (ir::Reg r : d->zero_at_start) {
    slots[r] = 0;
    if (d->plane[r] != kNoPlane) detail::fill_plane(plane(r), 0, n);
  }
  const auto& params = d->program.params;
  const auto& values = parameters->all_bits();
  for (std::size_t i = 0; i < params.size(); ++i) {
    for (std::size_t c = 0; c < params[i].regs.size(); ++c) {
      const ir::Reg r = params[i].regs[c];
      if (uniform(r)) {
        set_uniform(r, values[i][c]);
      } else {
        detail::fill_plane(plane(r), values[i][c], n);
      }
    }
  }
  for (const detail::InputSlot& input : d->inputs) {
    const float* array = detail::input_array(batch, input.source, input.component);
    if (uniform(input.reg)) {  // time and tile: the uniform inputs
      set_uniform(input.reg, std::bit_cast<Bits>(
                                 detail::input_default(batch, input.source, input.component)));
    } else if (array) {
      std::memcpy(plane(input.reg), array + offset, n * sizeof(float));
    } else {
      const float v = detail::input_default(batch, input.source, input.component);
      detail::fill_plane(plane(input.reg), std::bit_cast<Bits>(v), n);
    }
  }
  for (std::size_t k = 0; k < d->fields.size(); ++k) {
    const ir::Reg r = d->fields[k].reg;  // always varying: it has a plane
    if (const float* field_values = field_arrays[k]) {
      std::memcpy(plane(r), field_values + offset, n * sizeof(float));
    } else {
      detail::fill_plane(plane(r), 0, n);
    }
  }
  std::fill(loop_counters.begin(), loop_counters.end(), 0);
}

void BatchExecutor::State::execute() {
  const std::vector<DecodedInstruction>& code = d->code;
  std::size_t pc = 0;
  while (pc < code.size()) {
    const DecodedInstruction& in = code[pc];
    switch (in.exec) {
      case Exec::Lane:
        if (in.uniform) {
          in.kernel(operand[in.dst], operand.data() + in.src, 1);
          broadcast_destinations(in);
        } else {
          in.kernel(operand[in.dst], operand.data() + in.src, n);
        }
        break;
      case Exec::Const:
        if (in.uniform) {
          set_uniform(d->dst(in)[0], in.imm);
        } else {
          detail::fill_plane(plane(d->dst(in)[0]), in.imm, n);
        }
        break;
      case Exec::DFdx:
      case Exec::DFdy:
        run_derivative(in);
        break;
      case Exec::Noise:
        run_noise(in);
        break;
      case Exec::Spline:
        run_spline(in);
        break;
      case Exec::Texture:
        run_texture(in);
        break;
      case Exec::Jump:
        pc = in.target;
        continue;
      case Exec::BranchNone:
      case Exec::BranchAny: {
        const ir::Reg m = d->src(in)[0];
        const bool any = uniform(m) ? slots[m] != 0 : detail::any_lane(plane(m), n);
        if (any == (in.exec == Exec::BranchAny)) {
          pc = in.target;
          continue;
        }
        break;
      }
      case Exec::LoopBegin:
        loop_counters[in.imm] = 0;
        break;
      case Exec::LoopTick:
        detail::tick_loop(*d, in, loop_counters[in.imm], options.max_iterations);
        break;
      case Exec::Label:
        break;
    }
    ++pc;
  }
}

void BatchExecutor::State::run_derivative(const DecodedInstruction& in) {
  const ir::Reg dst = d->dst(in)[0], src = d->src(in)[0];
  if (in.uniform) {
    set_uniform(dst, 0);  // a uniform value does not change across the quad
  } else if (uniform(src) || !quads) {
    detail::fill_plane(plane(dst), 0, n);
  } else if (in.exec == Exec::DFdx) {
    detail::dfdx_quads(plane(dst), plane(src), n);
  } else {
    detail::dfdy_quads(plane(dst), plane(src), n);
  }
}

void BatchExecutor::State::run_noise(const DecodedInstruction& in) {
  const ir::NoiseSite& site = d->program.noise_sites[in.site];
  const ir::Reg* src = d->src(in);
  const ir::Reg* dst = d->dst(in);
  const std::size_t dims = site.dims, outs = site.destination_count();
  bool config_uniform = true, coords_uniform = true;
  for (std::size_t i = 0; i < in.src_count; ++i)
    (i < dims ? coords_uniform : config_uniform) &= uniform(src[i]);

  if (config_uniform && coords_uniform) {  // one evaluation for the whole chunk
    Bits in_bits[4 + ir::kNoiseConfigCount + 4], out_bits[5];
    for (std::size_t i = 0; i < in.src_count; ++i) in_bits[i] = slots[src[i]];
    const noise::Noise& noise =
        noise_cache.get(in.imm, site, detail::noise_config(site, in_bits));
    detail::noise_point(noise, site, in_bits, out_bits);
    for (std::size_t k = 0; k < outs; ++k) {
      if (in.uniform) {
        set_uniform(dst[k], out_bits[k]);
      } else {
        detail::fill_plane(plane(dst[k]), out_bits[k], n);
      }
    }
    return;
  }

  // Coordinates (and the results) go through float scratch arrays, which the noise library
  // reads and writes, so a destination may also be a coordinate.
  const float* coords[4];
  float* results[5];
  for (std::size_t a = 0; a < dims; ++a) {
    std::memcpy(scratch_in.data() + a * kBatchLanes, plane(src[a]), n * sizeof(float));
    coords[a] = scratch_in.data() + a * kBatchLanes;
  }
  for (std::size_t k = 0; k < outs; ++k) results[k] = scratch_out.data() + k * kBatchLanes;

  if (config_uniform) {
    Bits in_bits[4 + ir::kNoiseConfigCount + 4] = {};
    for (std::size_t i = dims; i < in.src_count; ++i) in_bits[i] = slots[src[i]];
    const noise::Noise& noise =
        noise_cache.get(in.imm, site, detail::noise_config(site, in_bits));
    noise.evaluate(n, coords, results[0], site.gradient ? results + 1 : nullptr);
  } else {
    // Config operands that vary (a program the uniform pass has not marked): one call per run
    // of lanes with equal config.
    auto config_at = [&](std::size_t lane) {
      Bits in_bits[4 + ir::kNoiseConfigCount + 4] = {};
      for (std::size_t i = dims; i < in.src_count; ++i) in_bits[i] = plane(src[i])[lane];
      return detail::noise_config(site, in_bits);
    };
    for (std::size_t begin = 0; begin < n;) {
      const detail::NoiseConfigBits config = config_at(begin);
      std::size_t end = begin + 1;
      while (end < n && config_at(end) == config) ++end;
      const noise::Noise& noise = noise_cache.get(in.imm, site, config);
      const float* c[4];
      float* r[5];
      for (std::size_t a = 0; a < dims; ++a) c[a] = coords[a] + begin;
      for (std::size_t k = 0; k < outs; ++k) r[k] = results[k] + begin;
      noise.evaluate(end - begin, c, r[0], site.gradient ? r + 1 : nullptr);
      begin = end;
    }
  }
  for (std::size_t k = 0; k < outs; ++k)
    std::memcpy(plane(dst[k]), results[k], n * sizeof(float));
}

void BatchExecutor::State::run_texture(const DecodedInstruction& in) {
  const TextureImage& texture = *parameters->textures()[in.site];
  const ir::TextureMode mode = ir::texture_mode(in.imm);
  const ir::Reg* src = d->src(in);
  const ir::Reg* dst = d->dst(in);
  if (in.uniform) {  // uniform coordinates: derivatives 0, one lookup for the chunk
    Bits in_bits[6] = {}, out_bits[4] = {};
    for (std::uint32_t i = 0; i < in.src_count; ++i) in_bits[i] = slots[src[i]];
    detail::texture_lookup(texture, mode, in_bits, {}, out_bits);
    for (std::uint32_t k = 0; k < in.dst_count; ++k) set_uniform(dst[k], out_bits[k]);
    return;
  }
  // Results go to scratch first: a destination may also be a source.
  scratch_bits.resize(std::size_t{4} * kBatchLanes);
  const bool implicit = mode == ir::TextureMode::Implicit || mode == ir::TextureMode::Bias;
  for (std::size_t lane = 0; lane < n; ++lane) {
    Bits in_bits[6] = {}, out_bits[4] = {};
    for (std::uint32_t i = 0; i < in.src_count; ++i) in_bits[i] = plane(src[i])[lane];
    detail::UvDerivatives quad;
    if (implicit && quads) {
      const std::size_t q = lane & ~std::size_t{3};
      float u[4], v[4], du[4], dv[4];
      for (std::size_t l = 0; l < 4; ++l) {
        u[l] = std::bit_cast<float>(plane(src[0])[q + l]);
        v[l] = std::bit_cast<float>(plane(src[1])[q + l]);
      }
      detail::quad_dfdx(u, du);
      detail::quad_dfdx(v, dv);
      quad.dudx = du[lane & 3];
      quad.dvdx = dv[lane & 3];
      detail::quad_dfdy(u, du);
      detail::quad_dfdy(v, dv);
      quad.dudy = du[lane & 3];
      quad.dvdy = dv[lane & 3];
    }
    detail::texture_lookup(texture, mode, in_bits, quad, out_bits);
    for (std::uint32_t k = 0; k < in.dst_count; ++k) scratch_bits[k * kBatchLanes + lane] = out_bits[k];
  }
  for (std::uint32_t k = 0; k < in.dst_count; ++k)
    std::memcpy(plane(dst[k]), scratch_bits.data() + k * kBatchLanes, n * sizeof(Bits));
}

void BatchExecutor::State::run_spline(const DecodedInstruction& in) {
  const std::uint32_t k = in.imm;
  const ir::Reg* src = d->src(in);
  const ir::Reg* dst = d->dst(in);
  const std::size_t knot_count = (in.src_count - 1) / k;
  bool knots_uniform = true;
  for (std::size_t i = 1; i < in.src_count; ++i) knots_uniform &= uniform(src[i]);

  if (in.uniform) {
    scratch_bits.resize(in.src_count);
    for (std::size_t i = 0; i < in.src_count; ++i) scratch_bits[i] = slots[src[i]];
    Bits out_bits[4];
    detail::spline_point(k, scratch_bits.data(), in.src_count, out_bits, knots);
    for (std::uint32_t c = 0; c < k; ++c) set_uniform(dst[c], out_bits[c]);
    return;
  }
  if (knots_uniform) {
    // One batched call per component; t is copied first because a destination may be t.
    float* t = scratch_in.data();
    std::memcpy(t, plane(src[0]), n * sizeof(float));
    scratch_bits.resize(in.src_count);
    for (std::size_t i = 1; i < in.src_count; ++i) scratch_bits[i] = slots[src[i]];
    if (k == 3) {
      // A colour map: one pass that finds each lane's span once for all three channels (the
      // same per-channel arithmetic as three passes, so the same bits).
      colour_knots.resize(knot_count);
      for (std::size_t j = 0; j < knot_count; ++j)
        for (std::uint32_t c = 0; c < 3; ++c)
          colour_knots[j][c] = std::bit_cast<float>(scratch_bits[1 + j * 3 + c]);
      colour_out.resize(3 * kBatchLanes);
      float* rgb[3] = {colour_out.data(), colour_out.data() + kBatchLanes,
                       colour_out.data() + 2 * kBatchLanes};
      noise::spline(t, n, colour_knots, rgb[0], rgb[1], rgb[2]);
      for (std::uint32_t c = 0; c < 3; ++c) std::memcpy(plane(dst[c]), rgb[c], n * sizeof(float));
      return;
    }
    for (std::uint32_t c = 0; c < k; ++c) {
      detail::gather_knots(k, c, scratch_bits.data() + 1, knot_count, knots);
      noise::spline(t, n, knots, scratch_out.data());
      std::memcpy(plane(dst[c]), scratch_out.data(), n * sizeof(float));
    }
    return;
  }
  scratch_bits.resize(in.src_count);
  for (std::size_t lane = 0; lane < n; ++lane) {
    for (std::size_t i = 0; i < in.src_count; ++i) scratch_bits[i] = plane(src[i])[lane];
    Bits out_bits[4];
    detail::spline_point(k, scratch_bits.data(), in.src_count, out_bits, knots);
    for (std::uint32_t c = 0; c < k; ++c) plane(dst[c])[lane] = out_bits[c];
  }
}

BatchExecutor::BatchExecutor(const Executable& executable, const ParameterValues& parameters,
                             ExecOptions options)
    : state_(std::make_unique<State>(executable, parameters, options)) {
  detail::check_parameters(executable, parameters);
}
BatchExecutor::~BatchExecutor() = default;
BatchExecutor::BatchExecutor(BatchExecutor&&) noexcept = default;
BatchExecutor& BatchExecutor::operator=(BatchExecutor&&) noexcept = default;

void BatchExecutor::run(const ShadingBatch& batch, const OutputBatch& out) {
  State& s = *state_;
  detail::check_batch(batch);
  const std::vector<const ir::Output*> named = detail::named_outputs(s.executable, out);
  s.quads = batch.quads;
  detail::resolve_fields(*s.d, batch, s.field_arrays);
  for (std::size_t offset = 0; offset < batch.count; offset += kBatchLanes) {
    s.n = std::min(kBatchLanes, batch.count - offset);
    s.load(batch, offset);
    s.execute();
    detail::store_outputs(*s.d, named, batch, out, offset, s.n, [&s](ir::Reg r) {
      return s.uniform(r) ? detail::Column{&s.slots[r], 0} : detail::Column{s.plane(r), 1};
    });
  }
}

}  // namespace proctex::vm
