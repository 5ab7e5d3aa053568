#pragma once
// The public face of the texture engine: compile a PTL program (or IR text) once into a Texture,
// then evaluate it over pixel grids (bake.h) and point lists (points.h) with any parameter
// values (parameters.h), from any number of threads.
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "proctex/base/diagnostic.h"
#include "proctex/ir/passes.h"
#include "proctex/ir/program.h"
#include "proctex/vm/executable.h"

namespace proctex::texture {

struct CompileOptions {
  bool optimize = true;
  // When set, receives the IR after each compiler step (`proctex ir --passes`).
  std::function<void(const std::string& step, const ir::Program&)> dump;
};

class Texture;

struct CompileResult {
  std::shared_ptr<const Texture> texture;  // null when there are errors
  std::vector<Diagnostic> diagnostics;     // errors and warnings, in source order
  std::string file_name;
  std::string source;
  // Every diagnostic as "file:line:col: error: ..." with the source line and a caret.
  std::string formatted() const { return format_diagnostics(diagnostics, file_name, source); }
};

class Texture {
 public:
  // PTL source. `file_name` is used in messages only.
  static CompileResult compile(std::string_view source, std::string_view file_name,
                               const CompileOptions& options = {});
  // IR text (ir/printer.h); the front end is not involved.
  static CompileResult assemble(std::string_view ir_text, std::string_view file_name,
                                const CompileOptions& options = {});
  // Reads the file (PTL, or IR when the name ends in .ir); a missing file is a diagnostic.
  static CompileResult load(const std::string& path, const CompileOptions& options = {});

  const ir::Program& program() const { return program_; }
  const vm::Executable& executable() const { return *executable_; }
  const std::string& file_name() const { return file_name_; }
  // The names of the texture's surface fields (`in float b;` where b is not a built-in input),
  // in declaration order: what a caller supplies per point through vm::ShadingBatch::fields
  // (a field it does not supply reads 0).
  std::vector<std::string> field_inputs() const;

  Texture(ir::Program program, std::string file_name);

 private:
  ir::Program program_;
  std::shared_ptr<const vm::Executable> executable_;
  std::string file_name_;
};

}  // namespace proctex::texture
