#include "proctex/glsl/detail/control_flow.h"

#include <optional>
#include <string>

#include "proctex/glsl/emitter.h"

namespace proctex::glsl::detail {

namespace {

constexpr std::size_t kNone = static_cast<std::size_t>(-1);

struct Construct {
  bool loop = false;
  std::uint32_t label = 0;  // loop: its top; if: its end
  std::size_t end = 0;      // loop: the back edge's index; if: the end label's index
  std::optional<std::uint32_t> exit;  // loop: the label right after the back edge
  bool flat = false;  // if: emitted without its `if`, see below
};

// Derivatives are undefined in GLSL under control flow that differs between the pixels of a
// quad, while the VM computes them on every lane of a batch. The masks (`sel`) already keep
// inactive lanes' results out, so an if whose body takes a derivative runs unconditionally.
bool takes_derivative(const std::vector<ir::Instruction>& code, std::size_t begin, std::size_t end) {
  for (std::size_t i = begin; i < end; ++i)
    if (ir::op_info(code[i].op).flags & ir::kLaneCross) return true;
  return false;
}

[[noreturn]] void unstructured(const ir::Instruction& in, const std::string& what) {
  throw GlslError(in.loc, "internal error: the IR's control flow has a shape GLSL cannot express (" +
                              what + "); please report this program");
}

}  // namespace

std::vector<Step> structure(const ir::Program& program) {
  const auto& code = program.code;
  std::vector<std::size_t> label_at(program.label_count, kNone);
  for (std::size_t i = 0; i < code.size(); ++i)
    if (code[i].op == ir::Op::Label && code[i].imm < label_at.size()) label_at[code[i].imm] = i;
  // A label is a loop top when a later jmp goes back to it; the last such jmp closes the loop.
  std::vector<std::size_t> back_edge(program.label_count, kNone);
  for (std::size_t i = 0; i < code.size(); ++i)
    if (code[i].op == ir::Op::Jump && code[i].imm < label_at.size() && label_at[code[i].imm] < i)
      back_edge[code[i].imm] = i;

  std::vector<Step> steps(code.size(), Step::Plain);
  std::vector<Construct> open;
  auto innermost_end = [&]() { return open.empty() ? code.size() : open.back().end; };
  for (std::size_t i = 0; i < code.size(); ++i) {
    const ir::Instruction& in = code[i];
    const bool targets_label = in.op == ir::Op::Label || in.op == ir::Op::Jump ||
                               in.op == ir::Op::BranchNone || in.op == ir::Op::BranchAny;
    if (targets_label && (in.imm >= label_at.size() || label_at[in.imm] == kNone))
      unstructured(in, "a branch to a missing label");
    switch (in.op) {
      case ir::Op::Label: {
        if (!open.empty() && !open.back().loop && open.back().label == in.imm) {
          steps[i] = open.back().flat ? Step::Nothing : Step::CloseIf;
          open.pop_back();
        } else if (back_edge[in.imm] != kNone) {
          Construct loop{true, in.imm, back_edge[in.imm], std::nullopt};
          const std::size_t after = back_edge[in.imm] + 1;
          if (after < code.size() && code[after].op == ir::Op::Label) loop.exit = code[after].imm;
          if (loop.end > innermost_end()) unstructured(in, "overlapping loops");
          open.push_back(loop);
          steps[i] = Step::OpenLoop;
        } else {
          steps[i] = Step::Nothing;
        }
        break;
      }
      case ir::Op::Jump: {
        const std::size_t target = label_at[in.imm];
        if (target < i) {
          if (open.empty() || !open.back().loop || open.back().end != i)
            unstructured(in, "a jump back into the middle of a construct");
          steps[i] = Step::CloseLoop;
          open.pop_back();
        } else {
          if (target > innermost_end()) unstructured(in, "a jump out of a construct");
          steps[i] = Step::Nothing;
          for (std::size_t j = i + 1; j < target; ++j) steps[j] = Step::Dead;
          i = target - 1;  // the label itself is handled as usual
        }
        break;
      }
      case ir::Op::BranchNone:
      case ir::Op::BranchAny: {
        const bool none = in.op == ir::Op::BranchNone;
        const std::size_t target = label_at[in.imm];
        const Construct* loop = nullptr;
        for (auto c = open.rbegin(); c != open.rend(); ++c)
          if (c->loop) { loop = &*c; break; }
        if (loop && loop->exit == in.imm) {  // inside an if of the loop too: break leaves the loop
          steps[i] = none ? Step::BreakUnless : Step::BreakIf;
        } else if (none && target > i && target <= innermost_end()) {
          const bool flat = takes_derivative(code, i + 1, target);
          open.push_back(Construct{false, in.imm, target, std::nullopt, flat});
          steps[i] = flat ? Step::Nothing : Step::OpenIf;
        } else {
          unstructured(in, "a branch out of a construct");
        }
        break;
      }
      default: break;
    }
  }
  if (!open.empty()) unstructured(code.back(), "a construct that does not end");
  return steps;
}

}  // namespace proctex::glsl::detail
