#include "proctex/texture/evaluator.h"

namespace proctex::texture {

namespace {

std::variant<vm::BatchExecutor, vm::ScalarExecutor> make_executor(
    const Texture& texture, const vm::ParameterValues& parameters, const EvaluatorOptions& options) {
  vm::ExecOptions exec;
  exec.max_iterations = options.max_iterations;
  if (options.reference)
    return std::variant<vm::BatchExecutor, vm::ScalarExecutor>(
        std::in_place_type<vm::ScalarExecutor>, texture.executable(), parameters, exec);
  return std::variant<vm::BatchExecutor, vm::ScalarExecutor>(
      std::in_place_type<vm::BatchExecutor>, texture.executable(), parameters, exec);
}

}  // namespace

Evaluator::Evaluator(const Texture& texture, const vm::ParameterValues& parameters,
                     const EvaluatorOptions& options)
    : options_(options), executor_(make_executor(texture, parameters, options)) {}

void Evaluator::run(vm::ShadingBatch batch, const vm::OutputBatch& out) {
  batch.time = options_.time;
  batch.tile[0] = options_.tile[0];
  batch.tile[1] = options_.tile[1];
  std::visit([&](auto& executor) { executor.run(batch, out); }, executor_);
}

}  // namespace proctex::texture
