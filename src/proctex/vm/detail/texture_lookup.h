#pragma once
// One `texture` instruction at one lane (ir/program.h TextureMode), for both executors: the
// derivatives of u and v along x and y come from the caller (the 2x2 quad), since only it knows
// the lanes around this one.
#include <bit>
#include <cmath>
#include <cstdint>

#include "proctex/ir/program.h"
#include "proctex/vm/texture_image.h"

namespace proctex::vm::detail {

struct UvDerivatives {
  float dudx = 0.0f, dvdx = 0.0f, dudy = 0.0f, dvdy = 0.0f;
};

inline void texture_lookup(const TextureImage& t, ir::TextureMode mode, const std::uint32_t* src,
                           const UvDerivatives& quad, std::uint32_t* out) {
  auto f = [&](int i) { return std::bit_cast<float>(src[i]); };
  auto i32 = [&](int i) { return static_cast<std::int32_t>(src[i]); };
  std::array<float, 4> rgba{};
  switch (mode) {
    case ir::TextureMode::Implicit:
    case ir::TextureMode::Bias: {
      float lod = level_of_detail(t, quad.dudx, quad.dvdx, quad.dudy, quad.dvdy);
      if (mode == ir::TextureMode::Bias) lod += f(2);
      rgba = sample(t, f(0), f(1), lod);
      break;
    }
    case ir::TextureMode::Lod: rgba = sample(t, f(0), f(1), f(2)); break;
    case ir::TextureMode::Grad: rgba = sample(t, f(0), f(1), level_of_detail(t, f(2), f(3), f(4), f(5))); break;
    case ir::TextureMode::Fetch: rgba = fetch(t, i32(0), i32(1), i32(2)); break;
    case ir::TextureMode::Size: {
      const int level = i32(0);
      const bool valid = level >= 0 && level < static_cast<int>(t.levels.size());
      out[0] = static_cast<std::uint32_t>(valid ? t.levels[static_cast<std::size_t>(level)].width : 0);
      out[1] = static_cast<std::uint32_t>(valid ? t.levels[static_cast<std::size_t>(level)].height : 0);
      return;
    }
  }
  for (int k = 0; k < 4; ++k) out[k] = std::bit_cast<std::uint32_t>(rgba[static_cast<std::size_t>(k)]);
}

}  // namespace proctex::vm::detail
