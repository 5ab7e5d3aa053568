#include "vm_constant_evaluator.h"

#include "proctex/vm/evaluate_constant.h"

namespace proctex::testing {

const ir::ConstantEvaluator& vm_constant_evaluator() {
  static const ir::ConstantEvaluator evaluate = vm::evaluate_constant;
  return evaluate;
}

}  // namespace proctex::testing
