#pragma once
// The VM's constant evaluator (vm::evaluate_constant), for the tests of modules that may not
// include vm: lang's tests compile PTL, and lang::compile needs an evaluator for constant
// expressions. lang and vm meet in ir; this wires them together for a test the way the texture
// module does for users.
#include "proctex/ir/passes.h"

namespace proctex::testing {

const ir::ConstantEvaluator& vm_constant_evaluator();

}  // namespace proctex::testing
