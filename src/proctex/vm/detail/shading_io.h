#pragma once
// Moving shading inputs into registers and register values into outputs: the rules of batch.h,
// shared by both executors so that they cannot differ.
#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "proctex/vm/batch.h"
#include "proctex/vm/detail/decoded.h"
#include "proctex/vm/executable.h"
#include "proctex/vm/parameter_values.h"

namespace proctex::vm::detail {

// The caller's array for an input component, or null when it is to take its default.
inline const float* input_array(const ShadingBatch& batch, InputSource source, int c) {
  switch (source) {
    case InputSource::P: return batch.P[c];
    case InputSource::N: return batch.N[c];
    case InputSource::Uv: return batch.uv[c];
    case InputSource::Pref: return batch.Pref[c] ? batch.Pref[c] : batch.P[c];
    case InputSource::I: return batch.I[c];
    case InputSource::Time: return nullptr;
    case InputSource::Tile: return nullptr;
    case InputSource::C: return batch.C[c];
    case InputSource::Cd: return batch.Cd[c];
    case InputSource::FragCoord: return batch.frag_coord[c & 1];
  }
  return nullptr;
}

inline float input_default(const ShadingBatch& batch, InputSource source, int c) {
  switch (source) {
    case InputSource::N: return c == 2 ? 1.0f : 0.0f;
    case InputSource::I: return c == 2 ? -1.0f : 0.0f;
    case InputSource::Time: return batch.time;
    case InputSource::Tile: return batch.tile[c & 1];
    case InputSource::Cd: return 1.0f;
    default: return 0.0f;
  }
}

// Input component c of lane i of the batch.
inline float input_value(const ShadingBatch& batch, InputSource source, int c, std::size_t i) {
  const float* array = input_array(batch, source, c);
  return array ? array[i] : input_default(batch, source, c);
}

// field_arrays[k] = the batch's values for field slot k (Decoded::fields), or null when the
// batch does not supply it (the field then reads 0). field_arrays has one entry per slot.
void resolve_fields(const Decoded& d, const ShadingBatch& batch, std::vector<const float*>& field_arrays);

// The program outputs that out.other asks for, in its order; UserError for a name it lacks.
std::vector<const ir::Output*> named_outputs(const Executable& executable, const OutputBatch& out);

// Parameter values must be made for the executable they are used with, and bind every image
// texture (UserError naming the sampler otherwise).
void check_parameters(const Executable& executable, const ParameterValues& parameters);

// Checks what the executors assume of a batch (quads need count % 4 == 0, field names are
// distinct).
void check_batch(const ShadingBatch& batch);

// An output register's value as a float.
inline float output_value(ir::Type type, std::uint32_t bits) {
  switch (type) {
    case ir::Type::Float: return std::bit_cast<float>(bits);
    case ir::Type::Int: return static_cast<float>(std::bit_cast<std::int32_t>(bits));
    case ir::Type::Bool: return bits ? 1.0f : 0.0f;
  }
  return 0.0f;
}

// A register's values on the lanes of a chunk: lane l at data[l * stride] (stride 0 for a
// uniform register held once).
struct Column {
  const std::uint32_t* data;
  std::size_t stride;
};

// dst[l] = the register's value on lane l as a float, for l in [0, n).
inline void store_column(ir::Type type, Column column, float* dst, std::size_t n) {
  if (column.stride == 0) {
    const float v = output_value(type, column.data[0]);
    for (std::size_t l = 0; l < n; ++l) dst[l] = v;
  } else if (type == ir::Type::Float && column.stride == 1) {
    std::memcpy(dst, column.data, n * sizeof(float));
  } else {
    for (std::size_t l = 0; l < n; ++l) dst[l] = output_value(type, column.data[l * column.stride]);
  }
}

// Writes the outputs of lanes [0, n), which are lanes [offset, offset + n) of the caller's
// batch; column(reg) gives a register's values on those lanes.
template <typename ColumnOf>
void store_outputs(const Decoded& d, const std::vector<const ir::Output*>& named,
                   const ShadingBatch& batch, const OutputBatch& out, std::size_t offset,
                   std::size_t n, ColumnOf column) {
  const auto& regs = d.program.regs;
  auto store = [&](ir::Reg r, float* dst) { store_column(regs[r].type, column(r), dst + offset, n); };
  auto fill = [&](float v, float* dst) {
    for (std::size_t l = 0; l < n; ++l) dst[offset + l] = v;
  };
  for (std::size_t c = 0; c < 4; ++c) {
    if (!out.color[c]) continue;
    if (c < d.color.size()) {
      store(d.color[c], out.color[c]);
    } else {
      fill(c == 3 ? 1.0f : 0.0f, out.color[c]);
    }
  }
  for (int c = 0; c < 3; ++c) {
    float* dst = out.normal[c];
    if (!dst) continue;
    if (static_cast<std::size_t>(c) < d.normal.size()) {
      store(d.normal[static_cast<std::size_t>(c)], dst);
    } else if (const float* n_in = input_array(batch, InputSource::N, c)) {
      std::memcpy(dst + offset, n_in + offset, n * sizeof(float));
    } else {
      fill(input_default(batch, InputSource::N, c), dst);
    }
  }
  if (out.opacity) {
    if (d.opacity) {
      store(*d.opacity, out.opacity);
    } else {
      fill(1.0f, out.opacity);
    }
  }
  if (d.program.discard) {
    const Column gone = column(*d.program.discard);
    for (std::size_t l = 0; l < n; ++l) {
      if (gone.data[l * gone.stride] == 0) continue;
      for (float* dst : out.color)
        if (dst) dst[offset + l] = 0.0f;
      if (out.opacity) out.opacity[offset + l] = 0.0f;
    }
  }
  for (std::size_t k = 0; k < named.size(); ++k) {
    const std::vector<float*>& planes = out.other[k].planes;
    for (std::size_t c = 0; c < planes.size() && c < named[k]->regs.size(); ++c)
      if (planes[c]) store(named[k]->regs[c], planes[c]);
  }
}

}  // namespace proctex::vm::detail
