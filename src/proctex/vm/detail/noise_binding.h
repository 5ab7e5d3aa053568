#pragma once
// Binds the IR's noise instruction to the noise library: the static NoiseSite plus the numeric
// config operands (seed, octaves, ..., periods) make a noise::NoiseSpec, compiled into a
// noise::Noise that each executor caches per instruction.
#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "proctex/ir/program.h"
#include "proctex/noise/noise.h"

namespace proctex::vm::detail {

// The bits of a noise instruction's config operands, in source order after the coordinates:
// seed, the float fields of ir::NoiseConfig, then (periodic only) the periods.
struct NoiseConfigBits {
  std::array<std::uint32_t, ir::kNoiseConfigCount + 4> bits{};
  bool operator==(const NoiseConfigBits&) const = default;
};

// Reads the config operands from the source bits of one lane (src has site.source_count()
// entries, coordinates first).
NoiseConfigBits noise_config(const ir::NoiseSite& site, const std::uint32_t* src);

noise::NoiseSpec noise_spec(const ir::NoiseSite& site, const NoiseConfigBits& config);

// One compiled noise per noise instruction, rebuilt only when its config changes. Building one
// throws UserError when the spec is impossible (noise::Noise's constructor).
class NoiseCache {
 public:
  explicit NoiseCache(std::size_t slots) : entries_(slots) {}
  const noise::Noise& get(std::uint32_t slot, const ir::NoiseSite& site,
                          const NoiseConfigBits& config);

 private:
  struct Entry {
    NoiseConfigBits config;
    std::optional<noise::Noise> noise;
  };
  std::vector<Entry> entries_;
};

// One lane of a noise instruction: src holds its source bits (coordinates first), dst receives
// the value and, when the site asks for it, the gradient.
void noise_point(const noise::Noise& noise, const ir::NoiseSite& site, const std::uint32_t* src,
                 std::uint32_t* dst);

// One lane of a spline instruction (ir::Op::Spline, k = components per knot): src holds
// `count` bits, t then the knots; dst receives k bits. knots is scratch space.
void spline_point(std::uint32_t k, const std::uint32_t* src, std::size_t count,
                  std::uint32_t* dst, std::vector<float>& knots);

// Knot component c of a spline's sources, gathered from bits (src without t).
inline void gather_knots(std::uint32_t k, std::uint32_t c, const std::uint32_t* knot_bits,
                         std::size_t knot_count, std::vector<float>& knots) {
  knots.resize(knot_count);
  for (std::size_t j = 0; j < knot_count; ++j)
    knots[j] = std::bit_cast<float>(knot_bits[j * k + c]);
}

}  // namespace proctex::vm::detail
