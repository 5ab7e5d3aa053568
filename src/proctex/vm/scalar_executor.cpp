#include "proctex/vm/scalar_executor.h"

#include <algorithm>
#include <bit>
#include <vector>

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

struct ScalarExecutor::State {
  Executable executable;  // a copy: shares the decoded program
  const detail::Decoded* d;
  const ParameterValues* parameters;
  ExecOptions options;
  std::size_t lanes = 1;     // 1, or 4 for a quad
  std::vector<Bits> regs;    // register r, lane l at r * 4 + l
  std::vector<const float*> field_arrays;  // per field slot: this run's values, or null
  std::vector<std::uint64_t> loop_counters;
  detail::NoiseCache noise_cache;
  std::vector<Bits> bits;    // scratch: one lane's sources
  std::vector<float> knots;  // scratch

  State(const Executable& e, const ParameterValues& p, ExecOptions o)
      : executable(e),
        d(&executable.decoded()),
        parameters(&p),
        options(o),
        regs(d->program.regs.size() * 4),
        loop_counters(d->loop_count),
        noise_cache(d->noise_instructions) {}

  Bits& reg(ir::Reg r, std::size_t lane) { return regs[std::size_t{r} * 4 + lane]; }
  void set_all(ir::Reg r, Bits value) {
    for (std::size_t l = 0; l < lanes; ++l) reg(r, l) = value;
  }

  void load(const ShadingBatch& batch, std::size_t first);
  void execute();
  void gather(const DecodedInstruction& in, std::size_t lane) {
    const ir::Reg* src = d->src(in);
    bits.resize(in.src_count);
    for (std::size_t i = 0; i < in.src_count; ++i) bits[i] = reg(src[i], lane);
  }
};

void ScalarExecutor::State::load(const ShadingBatch& batch, std::size_t first) {
  std::fill(regs.begin(), regs.end(), 0);
  const auto& params = d->program.params;
  for (std::size_t i = 0; i < params.size(); ++i)
    for (std::size_t c = 0; c < params[i].regs.size(); ++c)
      set_all(params[i].regs[c], parameters->all_bits()[i][c]);
  for (const detail::InputSlot& input : d->inputs) {
    for (std::size_t l = 0; l < lanes; ++l) {
      const float v = detail::input_value(batch, input.source, input.component, first + l);
      reg(input.reg, l) = std::bit_cast<Bits>(v);
    }
  }
  for (std::size_t k = 0; k < d->fields.size(); ++k) {
    const float* values = field_arrays[k];
    for (std::size_t l = 0; l < lanes; ++l)
      reg(d->fields[k].reg, l) = values ? std::bit_cast<Bits>(values[first + l]) : 0;
  }
  std::fill(loop_counters.begin(), loop_counters.end(), 0);
}

void ScalarExecutor::State::execute() {
  const std::vector<DecodedInstruction>& code = d->code;
  std::size_t pc = 0;
  while (pc < code.size()) {
    const DecodedInstruction& in = code[pc];
    const ir::Reg* dst = d->dst(in);
    std::size_t next = pc + 1;
    switch (in.exec) {
      case Exec::Lane:
        for (std::size_t l = 0; l < lanes; ++l) {
          gather(in, l);
          reg(dst[0], l) = in.lane(bits.data());
        }
        break;
      case Exec::Const:
        set_all(dst[0], in.imm);
        break;
      case Exec::DFdx:
      case Exec::DFdy: {
        const ir::Reg src = d->src(in)[0];
        float v[4] = {}, out[4] = {};
        if (lanes == 4 && !d->uniform[src]) {
          for (std::size_t l = 0; l < 4; ++l) v[l] = std::bit_cast<float>(reg(src, l));
          in.exec == Exec::DFdx ? detail::quad_dfdx(v, out) : detail::quad_dfdy(v, out);
        }
        for (std::size_t l = 0; l < lanes; ++l) reg(dst[0], l) = std::bit_cast<Bits>(out[l]);
        break;
      }
      case Exec::Noise: {
        const ir::NoiseSite& site = d->program.noise_sites[in.site];
        for (std::size_t l = 0; l < lanes; ++l) {
          gather(in, l);
          const noise::Noise& noise =
              noise_cache.get(in.imm, site, detail::noise_config(site, bits.data()));
          Bits out[5];
          detail::noise_point(noise, site, bits.data(), out);
          for (std::size_t k = 0; k < in.dst_count; ++k) reg(dst[k], l) = out[k];
        }
        break;
      }
      case Exec::Texture: {
        const TextureImage& texture = *parameters->textures()[in.site];
        const ir::TextureMode mode = ir::texture_mode(in.imm);
        const ir::Reg* src = d->src(in);
        // The quad's derivatives of u and v, as dFdx and dFdy take them (0 without a quad).
        float du_dx[4] = {}, dv_dx[4] = {}, du_dy[4] = {}, dv_dy[4] = {};
        if (lanes == 4 && (mode == ir::TextureMode::Implicit || mode == ir::TextureMode::Bias)) {
          float u[4], v[4];
          for (std::size_t l = 0; l < 4; ++l) {
            u[l] = std::bit_cast<float>(reg(src[0], l));
            v[l] = std::bit_cast<float>(reg(src[1], l));
          }
          detail::quad_dfdx(u, du_dx);
          detail::quad_dfdx(v, dv_dx);
          detail::quad_dfdy(u, du_dy);
          detail::quad_dfdy(v, dv_dy);
        }
        Bits out[4][4];
        for (std::size_t l = 0; l < lanes; ++l) {
          gather(in, l);
          detail::texture_lookup(texture, mode, bits.data(), {du_dx[l], dv_dx[l], du_dy[l], dv_dy[l]}, out[l]);
        }
        for (std::size_t l = 0; l < lanes; ++l)
          for (std::size_t k = 0; k < in.dst_count; ++k) reg(dst[k], l) = out[l][k];
        break;
      }
      case Exec::Spline:
        for (std::size_t l = 0; l < lanes; ++l) {
          gather(in, l);
          Bits out[4];
          detail::spline_point(in.imm, bits.data(), in.src_count, out, knots);
          for (std::size_t k = 0; k < in.dst_count; ++k) reg(dst[k], l) = out[k];
        }
        break;
      case Exec::Jump:
        next = in.target;
        break;
      case Exec::BranchNone:
      case Exec::BranchAny: {
        const ir::Reg m = d->src(in)[0];
        bool any = false;
        for (std::size_t l = 0; l < lanes; ++l) any = any || reg(m, l) != 0;
        if (any == (in.exec == Exec::BranchAny)) next = in.target;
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
    if (options.trace) {
      Bits values[5];
      for (std::size_t k = 0; k < in.dst_count && k < 5; ++k) values[k] = reg(dst[k], 0);
      options.trace(pc, std::span<const Bits>(values, std::min<std::size_t>(in.dst_count, 5)));
    }
    pc = next;
  }
}

ScalarExecutor::ScalarExecutor(const Executable& executable, const ParameterValues& parameters,
                               ExecOptions options)
    : state_(std::make_unique<State>(executable, parameters, options)) {
  detail::check_parameters(executable, parameters);
}
ScalarExecutor::~ScalarExecutor() = default;
ScalarExecutor::ScalarExecutor(ScalarExecutor&&) noexcept = default;
ScalarExecutor& ScalarExecutor::operator=(ScalarExecutor&&) noexcept = default;

void ScalarExecutor::run(const ShadingBatch& batch, const OutputBatch& out) {
  State& s = *state_;
  detail::check_batch(batch);
  const std::vector<const ir::Output*> named = detail::named_outputs(s.executable, out);
  s.lanes = batch.quads ? 4 : 1;
  detail::resolve_fields(*s.d, batch, s.field_arrays);
  for (std::size_t first = 0; first < batch.count; first += s.lanes) {
    s.load(batch, first);
    s.execute();
    detail::store_outputs(*s.d, named, batch, out, first, s.lanes,
                          [&s](ir::Reg r) { return detail::Column{&s.reg(r, 0), 1}; });
  }
}

}  // namespace proctex::vm
