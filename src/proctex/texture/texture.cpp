#include "proctex/texture/texture.h"

#include <fstream>
#include <sstream>

#include "proctex/ir/assembler.h"
#include "proctex/ir/verify.h"
#include "proctex/lang/compiler.h"
#include "proctex/vm/evaluate_constant.h"

namespace proctex::texture {

namespace {

// Verifies and optimises a program from either front end and wraps it up.
CompileResult finish(std::optional<ir::Program> program, std::vector<Diagnostic> diagnostics,
                     std::string_view source, std::string_view file_name,
                     const CompileOptions& options) {
  CompileResult result;
  result.file_name = file_name;
  result.source = source;
  result.diagnostics = std::move(diagnostics);
  if (!program) return result;
  program->source_name = file_name;
  std::vector<Diagnostic> problems = ir::verify(*program);
  if (problems.empty()) {
    ir::OptimizeOptions optimize;
    optimize.fold = optimize.remove_dead = options.optimize;
    optimize.dump = options.dump;
    problems = ir::optimize(*program, vm::evaluate_constant, optimize);
  }
  result.diagnostics.insert(result.diagnostics.end(), problems.begin(), problems.end());
  if (has_errors(result.diagnostics)) return result;
  result.texture = std::make_shared<const Texture>(std::move(*program), std::string(file_name));
  return result;
}

}  // namespace

Texture::Texture(ir::Program program, std::string file_name)
    : program_(std::move(program)),
      executable_(std::make_shared<const vm::Executable>(program_)),
      file_name_(std::move(file_name)) {}

std::vector<std::string> Texture::field_inputs() const {
  std::vector<std::string> names;
  for (const ir::FieldBinding& field : program_.fields) names.push_back(field.name);
  return names;
}

CompileResult Texture::compile(std::string_view source, std::string_view file_name,
                               const CompileOptions& options) {
  lang::CompileOutput output = lang::compile(source, file_name, vm::evaluate_constant);
  return finish(std::move(output.program), std::move(output.diagnostics), source, file_name,
                options);
}

CompileResult Texture::assemble(std::string_view ir_text, std::string_view file_name,
                                const CompileOptions& options) {
  ir::AssembleOutput output = ir::assemble(ir_text);
  return finish(std::move(output.program), std::move(output.diagnostics), ir_text, file_name,
                options);
}

CompileResult Texture::load(const std::string& path, const CompileOptions& options) {
  std::ifstream file(path, std::ios::binary);
  if (!file) {
    CompileResult result;
    result.file_name = path;
    result.diagnostics.push_back({Severity::Error, {}, "cannot open the file"});
    return result;
  }
  std::ostringstream text;
  text << file.rdbuf();
  if (path.ends_with(".ir")) return assemble(text.str(), path, options);
  return compile(text.str(), path, options);
}

}  // namespace proctex::texture
