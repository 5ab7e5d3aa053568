#pragma once
// A program ready to run: the ir::Program (verified and optimised by the IR passes) decoded
// once into the form both executors read. Immutable after construction, so one Executable may
// serve many executors on many threads at once; copies share the decoded form.
#include <memory>
#include <string_view>

#include "proctex/ir/program.h"

namespace proctex::vm {

namespace detail {
struct Decoded;
}

class Executable {
 public:
  // Resolves labels to pcs, picks each instruction's kernel, checks the uniform marks and lays
  // out the registers. Throws std::invalid_argument when the program is malformed (operand
  // counts, register, label, loop or noise-site indices out of range): the verifier's job, so
  // that is an internal error, not a user's.
  explicit Executable(ir::Program program);

  const ir::Program& program() const;
  // The output called `name`, or null.
  const ir::Output* find_output(std::string_view name) const;
  // Whether a register is uniform for the executors (its mark, checked against the code).
  bool uniform(ir::Reg reg) const;

  // The decoded form, for the executors.
  const detail::Decoded& decoded() const { return *decoded_; }

 private:
  std::shared_ptr<const detail::Decoded> decoded_;
};

}  // namespace proctex::vm
