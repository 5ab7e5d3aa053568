#pragma once
// Helpers for the VM tests: building small IR programs by hand, shading inputs, running both
// executors and comparing their outputs bit for bit.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "proctex/ir/program.h"
#include "proctex/vm/vm.h"

namespace proctex::vm::test {

using ir::Op;
using ir::Reg;
using ir::Type;

// A program under construction.
struct Builder {
  ir::Program p;

  Reg reg(Type type = Type::Float, std::string name = {}) {
    return p.add_register(type, std::move(name));
  }
  Reg input(const std::string& name, int component) {
    const Reg r = reg(Type::Float, name + "." + std::to_string(component));
    p.inputs.push_back({name, component, r});
    return r;
  }
  Reg field(const std::string& name) {
    const Reg r = reg(Type::Float, name);
    p.fields.push_back({name, r});
    return r;
  }
  Reg constant(float v) {
    const Reg r = reg(Type::Float);
    p.emit(Op::Const, {r}, {}, ir::float_bits(v));
    return r;
  }
  Reg constant_int(std::int32_t v) {
    const Reg r = reg(Type::Int);
    p.emit(Op::Const, {r}, {}, std::bit_cast<std::uint32_t>(v));
    return r;
  }
  Reg constant_bool(bool v) {
    const Reg r = reg(Type::Bool);
    p.emit(Op::Const, {r}, {}, v ? 1u : 0u);
    return r;
  }
  // dst = op(src...), dst of the op's destination type.
  Reg op(Op o, std::vector<Reg> src) {
    const char t = ir::op_info(o).dst_types[0];
    const Type type = t == 'i' ? Type::Int : t == 'b' ? Type::Bool : Type::Float;
    const Reg r = reg(type);
    p.emit(o, {r}, std::move(src));
    return r;
  }
  void assign(Op o, Reg dst, std::vector<Reg> src, std::uint32_t line = 0) {
    p.emit(o, {dst}, std::move(src), 0, SourceLoc{line, 1});
  }
  Reg param(const std::string& name, float value) {
    const Reg r = reg(Type::Float, name);
    p.params.push_back({name, "float", {r}, {ir::float_bits(value)}, {}});
    return r;
  }
  Reg param_int(const std::string& name, std::int32_t value) {
    const Reg r = reg(Type::Int, name);
    p.params.push_back({name, "int", {r}, {std::bit_cast<std::uint32_t>(value)}, {}});
    return r;
  }
  void color(std::vector<Reg> regs) { p.outputs.push_back({"gl_FragColor", ir::OutputRole::Color, regs}); }
  void output(const std::string& name, ir::OutputRole role, std::vector<Reg> regs) {
    p.outputs.push_back({name, role, std::move(regs)});
  }
  // Marks every register uniform; Executable demotes those that vary (so this is the most
  // uniform marking the code allows, as the uniform pass would give for these test programs).
  ir::Program uniform_marked() const {
    ir::Program q = p;
    for (auto& info : q.regs) info.uniform = true;
    return q;
  }
};

// Shading inputs with random values.
struct Inputs {
  std::vector<float> P[3], N[3], uv[2];
  float time = 0.5f;

  explicit Inputs(std::size_t count, std::uint32_t seed = 1, float lo = -4.0f, float hi = 4.0f) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(lo, hi);
    for (auto* a : {&P[0], &P[1], &P[2], &N[0], &N[1], &N[2], &uv[0], &uv[1]}) {
      a->resize(count);
      for (float& v : *a) v = u(rng);
    }
  }
  ShadingBatch batch(std::size_t count, bool quads = false, std::size_t offset = 0) const {
    ShadingBatch b;
    b.count = count;
    b.quads = quads;
    for (int c = 0; c < 3; ++c) b.P[c] = P[c].data() + offset;
    for (int c = 0; c < 3; ++c) b.N[c] = N[c].data() + offset;
    for (int c = 0; c < 2; ++c) b.uv[c] = uv[c].data() + offset;
    b.time = time;
    return b;
  }
};

// Output planes for `count` lanes, filled with a marker so that unwritten lanes show.
struct Outputs {
  std::vector<float> color[4], normal[3], opacity;
  std::vector<std::vector<float>> other;
  std::vector<std::string> other_names;

  explicit Outputs(std::size_t count, std::vector<std::string> names = {},
                   std::size_t components = 1)
      : other_names(std::move(names)) {
    for (auto& c : color) c.assign(count, -999.0f);
    for (auto& c : normal) c.assign(count, -999.0f);
    opacity.assign(count, -999.0f);
    other.assign(other_names.size() * components, std::vector<float>(count, -999.0f));
  }
  OutputBatch batch(std::size_t offset = 0) {
    OutputBatch b;
    for (int c = 0; c < 4; ++c) b.color[c] = color[c].data() + offset;
    for (int c = 0; c < 3; ++c) b.normal[c] = normal[c].data() + offset;
    b.opacity = opacity.data() + offset;
    const std::size_t per = other_names.empty() ? 0 : other.size() / other_names.size();
    for (std::size_t k = 0; k < other_names.size(); ++k) {
      NamedOutput named{other_names[k], {}};
      for (std::size_t c = 0; c < per; ++c) named.planes.push_back(other[k * per + c].data() + offset);
      b.other.push_back(named);
    }
    return b;
  }
  std::vector<const std::vector<float>*> planes() const {
    std::vector<const std::vector<float>*> all;
    for (auto& c : color) all.push_back(&c);
    for (auto& c : normal) all.push_back(&c);
    all.push_back(&opacity);
    for (auto& c : other) all.push_back(&c);
    return all;
  }
};

inline std::uint32_t bits(float v) { return std::bit_cast<std::uint32_t>(v); }

// Every output plane equal bit for bit.
inline void expect_same_bits(const Outputs& a, const Outputs& b, const std::string& what = {}) {
  const auto pa = a.planes(), pb = b.planes();
  ASSERT_EQ(pa.size(), pb.size());
  for (std::size_t k = 0; k < pa.size(); ++k) {
    ASSERT_EQ(pa[k]->size(), pb[k]->size());
    for (std::size_t i = 0; i < pa[k]->size(); ++i) {
      if (bits((*pa[k])[i]) != bits((*pb[k])[i])) {
        ADD_FAILURE() << what << ": plane " << k << " lane " << i << ": " << (*pa[k])[i]
                      << " vs " << (*pb[k])[i];
        return;
      }
    }
  }
}

template <typename Executor>
Outputs run_with(const Executable& exe, const ParameterValues& params, const Inputs& in,
                 std::size_t count, bool quads = false, std::vector<std::string> names = {},
                 std::size_t components = 1, ExecOptions options = {}) {
  Outputs out(count, std::move(names), components);
  Executor executor(exe, params, options);
  executor.run(in.batch(count, quads), out.batch());
  return out;
}

// Runs a program with both executors and expects the same bits; returns the batched result.
inline Outputs run_both(const Executable& exe, const ParameterValues& params, const Inputs& in,
                        std::size_t count, bool quads = false, std::vector<std::string> names = {},
                        std::size_t components = 1) {
  Outputs batched = run_with<BatchExecutor>(exe, params, in, count, quads, names, components);
  Outputs scalar = run_with<ScalarExecutor>(exe, params, in, count, quads, names, components);
  expect_same_bits(batched, scalar, "batched vs scalar");
  return batched;
}

}  // namespace proctex::vm::test
