#pragma once
// The iteration budget that turns a runaway loop into a clear error instead of a hang.
#include <cstdint>

#include "proctex/vm/detail/decoded.h"

namespace proctex::vm::detail {

// Throws the UserError for loop_tick `tick` passing `max_iterations`:
// "<source>:<line>: error: loop ran more than N iterations (raise --max-iterations ...)".
[[noreturn]] void loop_budget_exceeded(const Decoded& d, const DecodedInstruction& tick,
                                       std::uint64_t max_iterations);

// loop_tick: counts one iteration of its loop.
inline void tick_loop(const Decoded& d, const DecodedInstruction& tick, std::uint64_t& counter,
                      std::uint64_t max_iterations) {
  if (++counter > max_iterations) loop_budget_exceeded(d, tick, max_iterations);
}

}  // namespace proctex::vm::detail
