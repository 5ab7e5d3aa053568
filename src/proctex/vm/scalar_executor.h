#pragma once
// The scalar reference executor: runs a program on one point at a time (on one 2x2 quad at a
// time when the batch has quads, since derivatives need the quad), with every op's scalar
// function and no uniform shortcuts. Slow and simple; the batched executor must match it bit
// for bit.
#include <memory>

#include "proctex/vm/batch.h"
#include "proctex/vm/executable.h"
#include "proctex/vm/parameter_values.h"

namespace proctex::vm {

class ScalarExecutor {
 public:
  // As BatchExecutor's.
  ScalarExecutor(const Executable& executable, const ParameterValues& parameters,
                 ExecOptions options = {});
  ~ScalarExecutor();
  ScalarExecutor(ScalarExecutor&&) noexcept;
  ScalarExecutor& operator=(ScalarExecutor&&) noexcept;

  // As BatchExecutor::run.
  void run(const ShadingBatch& batch, const OutputBatch& out);

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace proctex::vm
