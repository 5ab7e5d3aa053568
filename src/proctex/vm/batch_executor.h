#pragma once
// The batched executor: runs a program over chunks of kBatchLanes lanes, each register a plane
// of 32-bit values (structure of arrays) and each instruction a loop over the plane that the
// compiler vectorises. Uniform instructions run once per chunk. Gives the same bits as the
// ScalarExecutor, for any batch size and however the caller splits its points.
#include <memory>

#include "proctex/vm/batch.h"
#include "proctex/vm/executable.h"
#include "proctex/vm/parameter_values.h"

namespace proctex::vm {

class BatchExecutor {
 public:
  // Shares the executable's decoded program and keeps a reference to `parameters`, which must
  // outlive the executor (set values between runs; each run reads them afresh) and belong to
  // the same Executable (else std::invalid_argument). One executor per thread: it owns its
  // registers and noise cache; many may share one Executable.
  BatchExecutor(const Executable& executable, const ParameterValues& parameters,
                ExecOptions options = {});
  ~BatchExecutor();
  BatchExecutor(BatchExecutor&&) noexcept;
  BatchExecutor& operator=(BatchExecutor&&) noexcept;

  // Evaluates lanes [0, batch.count) and writes their outputs. Throws UserError when a loop
  // passes the iteration budget, a noise call's spec is impossible or `out` names an output
  // the program lacks.
  void run(const ShadingBatch& batch, const OutputBatch& out);

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace proctex::vm
