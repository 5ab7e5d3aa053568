#include "proctex/ir/passes.h"

namespace proctex::ir {

std::vector<Diagnostic> optimize(Program& program, const ConstantEvaluator& evaluate,
                                 const OptimizeOptions& options) {
  if (options.dump) options.dump("lowered", program);
  for (int round = 0; round < 16; ++round) {
    int changes = 0;
    if (options.fold) {
      const int folded = fold_constants(program, evaluate);
      if (folded && options.dump) options.dump("fold_constants", program);
      changes += folded;
    }
    if (options.remove_dead) {
      const int removed = remove_dead_code(program);
      if (removed && options.dump) options.dump("remove_dead_code", program);
      changes += removed;
    }
    if (changes == 0) break;
  }
  mark_uniform(program);
  if (options.dump) options.dump("mark_uniform", program);
  return check_uniform_operands(program);
}

}  // namespace proctex::ir
