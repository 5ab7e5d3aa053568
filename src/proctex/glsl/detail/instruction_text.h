#pragma once
// One IR instruction (not control flow) as GLSL statements over the register locals.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "proctex/glsl/glsl_library.h"
#include "proctex/ir/program.h"

namespace proctex::glsl::detail {

class InstructionWriter {
 public:
  InstructionWriter(const ir::Program& program, std::uint64_t max_iterations);

  // The statements, without indentation; adds the functions they call to `library`. Throws
  // GlslError for what a GPU cannot run (a noise seed that is not a constant).
  std::vector<std::string> statements(const ir::Instruction& in, Library& library) const;

 private:
  std::vector<std::string> noise(const ir::Instruction& in, Library& library) const;
  std::vector<std::string> spline(const ir::Instruction& in, Library& library) const;
  std::vector<std::string> texture(const ir::Instruction& in) const;
  std::string expression(const ir::Instruction& in, Library& library) const;

  const ir::Program& program_;
  std::uint64_t max_iterations_;
  // The value of each register that exactly one instruction writes, a constant.
  std::vector<std::optional<std::uint32_t>> constant_;
};

}  // namespace proctex::glsl::detail
