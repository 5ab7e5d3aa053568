#pragma once
// The PTL virtual machine: executes ir::Programs over batches of shading points.
//
//   vm::Executable exe(std::move(program));     // decode once; share between threads
//   vm::ParameterValues params(exe);           // defaults; params.set("scale", {2.0});
//   vm::BatchExecutor run(exe, params);        // one per thread
//   run.run(shading_batch, output_batch);      // any number of lanes
//
// ScalarExecutor is the reference that BatchExecutor matches bit for bit; evaluate_constant
// serves the constant folder with the same op functions.
#include "proctex/vm/batch.h"            // IWYU pragma: export
#include "proctex/vm/batch_executor.h"   // IWYU pragma: export
#include "proctex/vm/evaluate_constant.h"  // IWYU pragma: export
#include "proctex/vm/executable.h"       // IWYU pragma: export
#include "proctex/vm/parameter_values.h" // IWYU pragma: export
#include "proctex/vm/scalar_executor.h"  // IWYU pragma: export
