#pragma once
// Moving shading inputs into registers and register values into outputs: the rules of batch.h,
// shared by both executors so that they cannot differ.
#include <bit>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "proctex/vm/batch.h"
#include "proctex/vm/detail/decoded.h"
#include "proctex/vm/executable.h"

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
  }
  return nullptr;
}

inline float input_default(const ShadingBatch& batch, InputSource source, int c) {
  switch (source) {
    case InputSource::N: return c == 2 ? 1.0f : 0.0f;
    case InputSource::I: return c == 2 ? -1.0f : 0.0f;
    case InputSource::Time: return batch.time;
    default: return 0.0f;
  }
}

// Input component c of lane i of the batch.
inline float input_value(const ShadingBatch& batch, InputSource source, int c, std::size_t i) {
  const float* array = input_array(batch, source, c);
  return array ? array[i] : input_default(batch, source, c);
}

// The program outputs that out.other asks for, in its order; UserError for a name it lacks.
std::vector<const ir::Output*> named_outputs(const Executable& executable, const OutputBatch& out);

// Checks what the executors assume of a batch (quads need count % 4 == 0).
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

// Writes the outputs of lanes [0, n), which are lanes [offset, offset + n) of the caller's
// batch; read(reg, lane) gives a register's bits on a lane.
template <typename Read>
void store_outputs(const Decoded& d, const std::vector<const ir::Output*>& named,
                   const ShadingBatch& batch, const OutputBatch& out, std::size_t offset,
                   std::size_t n, Read read) {
  const auto& regs = d.program.regs;
  auto value = [&](ir::Reg r, std::size_t lane) { return output_value(regs[r].type, read(r, lane)); };
  for (std::size_t lane = 0; lane < n; ++lane) {
    const std::size_t i = offset + lane;
    const bool discarded = d.program.discard && read(*d.program.discard, lane) != 0;
    for (std::size_t c = 0; c < 4; ++c) {
      if (!out.color[c]) continue;
      float v = c == 3 ? 1.0f : 0.0f;
      if (c < d.color.size()) v = value(d.color[c], lane);
      out.color[c][i] = discarded ? 0.0f : v;
    }
    for (int c = 0; c < 3; ++c) {
      if (!out.normal[c]) continue;
      out.normal[c][i] = static_cast<std::size_t>(c) < d.normal.size()
                             ? value(d.normal[static_cast<std::size_t>(c)], lane)
                             : input_value(batch, InputSource::N, c, i);
    }
    if (out.opacity) {
      const float v = d.opacity ? value(*d.opacity, lane) : 1.0f;
      out.opacity[i] = discarded ? 0.0f : v;
    }
    for (std::size_t k = 0; k < named.size(); ++k) {
      const std::vector<float*>& planes = out.other[k].planes;
      for (std::size_t c = 0; c < planes.size() && c < named[k]->regs.size(); ++c)
        if (planes[c]) planes[c][i] = value(named[k]->regs[c], lane);
    }
  }
}

}  // namespace proctex::vm::detail
