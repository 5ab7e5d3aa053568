// Surface fields: float inputs the caller supplies by name (ShadingBatch::fields). Both
// executors read them alike, a field the batch lacks reads 0, and derivatives of a field on
// quads are those of any varying input.
#include <gtest/gtest.h>

#include <span>
#include <stdexcept>

#include "proctex/vm/vm_test_util.h"

namespace proctex::vm::test {
namespace {

template <typename Executor>
Outputs run_fields(const Executable& exe, const ParameterValues& params, ShadingBatch batch,
                   std::span<const FieldInput> fields) {
  Outputs out(batch.count);
  batch.fields = fields;
  Executor(exe, params).run(batch, out.batch());
  return out;
}

// color = (b * P.x, a, b + a, 1), with a, b fields.
ir::Program two_field_program() {
  Builder b;
  const Reg x = b.input("P", 0);
  const Reg fb = b.field("b");
  const Reg fa = b.field("a");
  b.color({b.op(Op::FMul, {fb, x}), fa, b.op(Op::FAdd, {fb, fa}), b.constant(1.0f)});
  return b.uniform_marked();
}

std::vector<float> ramp(std::size_t count, float scale, float offset) {
  std::vector<float> values(count);
  for (std::size_t i = 0; i < count; ++i) values[i] = offset + scale * static_cast<float>(i);
  return values;
}

TEST(VmFields, AreMatchedByNameAndReadPerLane) {
  const Executable exe(two_field_program());
  for (const ir::FieldBinding& field : exe.program().fields) EXPECT_FALSE(exe.uniform(field.reg));
  const ParameterValues params(exe);
  constexpr std::size_t kCount = 1000;  // several chunks of the batched executor
  const Inputs in(kCount, 3);
  const std::vector<float> a = ramp(kCount, 0.001f, -0.5f), b = ramp(kCount, -0.003f, 2.0f);
  const std::vector<float> other(kCount, 99.0f);
  // Another order than the program's, and a field the program does not read.
  const FieldInput fields[] = {{"other", other.data()}, {"a", a.data()}, {"b", b.data()}};
  const Outputs batched = run_fields<BatchExecutor>(exe, params, in.batch(kCount), fields);
  const Outputs scalar = run_fields<ScalarExecutor>(exe, params, in.batch(kCount), fields);
  expect_same_bits(batched, scalar, "batched vs scalar");
  for (std::size_t i = 0; i < kCount; ++i) {
    EXPECT_EQ(batched.color[0][i], b[i] * in.P[0][i]) << i;
    EXPECT_EQ(batched.color[1][i], a[i]) << i;
    EXPECT_EQ(batched.color[2][i], b[i] + a[i]) << i;
  }
  // The points in uneven pieces, each with its own slice of the fields: the same bits.
  Outputs pieces(kCount);
  BatchExecutor run(exe, params);
  std::size_t offset = 0;
  for (std::size_t size : {3, 254, 1, 500, 242}) {
    const FieldInput slice[] = {{"a", a.data() + offset}, {"b", b.data() + offset}};
    ShadingBatch batch = in.batch(size, false, offset);
    batch.fields = slice;
    run.run(batch, pieces.batch(offset));
    offset += size;
  }
  expect_same_bits(pieces, batched, "split");
}

// A field the batch does not supply, or supplies without values, reads 0 on every lane, in
// every batch, whatever an earlier batch supplied.
TEST(VmFields, MissingFieldsReadZero) {
  const Executable exe(two_field_program());
  const ParameterValues params(exe);
  constexpr std::size_t kCount = 300;
  const Inputs in(kCount);
  const std::vector<float> a = ramp(kCount, 0.01f, 1.0f), b = ramp(kCount, 0.02f, -3.0f);
  const FieldInput both[] = {{"a", a.data()}, {"b", b.data()}};
  const FieldInput only_a[] = {{"a", a.data()}, {"b", nullptr}};
  for (std::span<const FieldInput> fields : {std::span<const FieldInput>(only_a),
                                             std::span<const FieldInput>(only_a, 1),
                                             std::span<const FieldInput>()}) {
    const bool has_a = !fields.empty();
    const Outputs batched = run_fields<BatchExecutor>(exe, params, in.batch(kCount), fields);
    const Outputs scalar = run_fields<ScalarExecutor>(exe, params, in.batch(kCount), fields);
    expect_same_bits(batched, scalar, "batched vs scalar");
    for (std::size_t i = 0; i < kCount; ++i) {
      EXPECT_EQ(bits(batched.color[0][i]), bits(0.0f * in.P[0][i])) << i;
      EXPECT_EQ(batched.color[1][i], has_a ? a[i] : 0.0f) << i;
      EXPECT_EQ(batched.color[2][i], has_a ? a[i] : 0.0f) << i;
    }
  }
  // One executor: a batch with b, then one without.
  for (int which = 0; which < 2; ++which) {
    Outputs first(kCount), second(kCount);
    ShadingBatch with_b = in.batch(kCount), without_b = in.batch(kCount);
    with_b.fields = both;
    without_b.fields = std::span<const FieldInput>(only_a, 1);
    if (which == 0) {
      BatchExecutor run(exe, params);
      run.run(with_b, first.batch());
      run.run(without_b, second.batch());
    } else {
      ScalarExecutor run(exe, params);
      run.run(with_b, first.batch());
      run.run(without_b, second.batch());
    }
    EXPECT_EQ(first.color[2][5], b[5] + a[5]);
    EXPECT_EQ(second.color[2][5], a[5]);
  }
}

// The field is uv.x * uv.y over a grid of 2x2 quads: dFdx and dFdy are its differences across
// and up the quad, exactly as for a product of inputs.
TEST(VmFields, DerivativesOnQuads) {
  Builder b;
  const Reg u = b.input("uv", 0), v = b.input("uv", 1);
  const Reg f = b.field("b");
  const Reg dx = b.op(Op::DFdx, {f}), dy = b.op(Op::DFdy, {f});
  const Reg dx_product = b.op(Op::DFdx, {b.op(Op::FMul, {u, v})});
  b.color({dx, dy, dx_product, b.constant(1.0f)});
  const Executable exe(b.uniform_marked());
  const ParameterValues params(exe);
  constexpr std::size_t kCount = 512;
  Inputs in(kCount);
  std::vector<float> field(kCount);
  for (std::size_t lane = 0; lane < kCount; ++lane) {
    const std::size_t q = lane / 4, corner = lane % 4;
    const std::size_t x = (q % 16) * 2 + corner % 2, y = (q / 16) * 2 + corner / 2;
    in.uv[0][lane] = static_cast<float>(x) * 0.25f;
    in.uv[1][lane] = static_cast<float>(y) * 0.125f;
    field[lane] = in.uv[0][lane] * in.uv[1][lane];
  }
  const FieldInput fields[] = {{"b", field.data()}};
  for (bool quads : {true, false}) {
    const Outputs batched = run_fields<BatchExecutor>(exe, params, in.batch(kCount, quads), fields);
    const Outputs scalar = run_fields<ScalarExecutor>(exe, params, in.batch(kCount, quads), fields);
    expect_same_bits(batched, scalar, quads ? "quads" : "no quads");
    for (std::size_t lane = 0; lane < kCount; ++lane) {
      const std::size_t q = lane & ~std::size_t{3}, corner = lane % 4;
      const float row = corner < 2 ? field[q + 1] - field[q] : field[q + 3] - field[q + 2];
      const float column = corner % 2 == 0 ? field[q + 2] - field[q] : field[q + 3] - field[q + 1];
      EXPECT_EQ(batched.color[0][lane], quads ? row : 0.0f) << lane;
      EXPECT_EQ(batched.color[1][lane], quads ? column : 0.0f) << lane;
      EXPECT_EQ(bits(batched.color[0][lane]), bits(batched.color[2][lane])) << lane;
    }
  }
}

TEST(VmFields, AFieldGivenTwiceIsAnError) {
  const Executable exe(two_field_program());
  const ParameterValues params(exe);
  const Inputs in(8);
  const std::vector<float> a(8, 1.0f);
  const FieldInput twice[] = {{"a", a.data()}, {"b", a.data()}, {"a", a.data()}};
  ShadingBatch batch = in.batch(8);
  batch.fields = twice;
  Outputs out(8);
  EXPECT_THROW(BatchExecutor(exe, params).run(batch, out.batch()), std::invalid_argument);
  EXPECT_THROW(ScalarExecutor(exe, params).run(batch, out.batch()), std::invalid_argument);
}

TEST(VmFields, MalformedFieldTablesAreRejected) {
  for (const char* name : {"", "P", "2b", "a b"}) {
    Builder b;
    b.color({b.field(name), b.constant(0.0f), b.constant(0.0f)});
    EXPECT_THROW(Executable{b.p}, std::invalid_argument) << name;
  }
  Builder twice;
  const Reg f = twice.field("b");
  twice.p.fields.push_back({"b", f});
  twice.color({f, f, f});
  EXPECT_THROW(Executable{twice.p}, std::invalid_argument);
}

}  // namespace
}  // namespace proctex::vm::test
