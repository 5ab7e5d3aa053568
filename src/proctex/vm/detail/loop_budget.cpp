#include "proctex/vm/detail/loop_budget.h"

#include <string>

#include "proctex/base/error.h"

namespace proctex::vm::detail {

void loop_budget_exceeded(const Decoded& d, const DecodedInstruction& tick,
                          std::uint64_t max_iterations) {
  const std::string source = d.program.source_name.empty() ? "<program>" : d.program.source_name;
  throw UserError(source + ":" + std::to_string(tick.loc.line) +
                  ": error: loop ran more than " + std::to_string(max_iterations) +
                  " iterations (raise --max-iterations if this is intended)");
}

}  // namespace proctex::vm::detail
