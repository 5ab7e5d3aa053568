#include "proctex/texture/trace.h"

#include <algorithm>
#include <bit>
#include <cstdio>
#include <map>
#include <regex>
#include <sstream>

#include "proctex/vm/scalar_executor.h"

namespace proctex::texture {

namespace {

std::vector<std::string> source_lines(const std::string& source) {
  std::vector<std::string> lines;
  std::istringstream in(source);
  for (std::string line; std::getline(in, line);) {
    const std::size_t a = line.find_first_not_of(" \t"), b = line.find_last_not_of(" \t\r");
    lines.push_back(a == std::string::npos ? "" : line.substr(a, b - a + 1));
  }
  return lines;
}

int components_of(const std::string& type) {
  if (type.size() == 4 && type.rfind("vec", 0) == 0) return type[3] - '0';
  if (type.size() == 5 && (type[0] == 'i' || type[0] == 'b') && type.compare(1, 3, "vec") == 0) return type[4] - '0';
  if (type.rfind("mat", 0) == 0 && type.size() == 4) return (type[3] - '0') * (type[3] - '0');
  return 1;
}

std::string format_value(std::uint32_t bits, ir::Type type) {
  char text[32];
  switch (type) {
    case ir::Type::Bool: return bits ? "true" : "false";
    case ir::Type::Int: std::snprintf(text, sizeof text, "%d", static_cast<std::int32_t>(bits)); return text;
    case ir::Type::Float: break;
  }
  std::snprintf(text, sizeof text, "%.6g", static_cast<double>(std::bit_cast<float>(bits)));
  return text;
}

// An executed instruction: where, its destinations' values and types.
struct Executed {
  std::size_t pc;
  std::vector<std::uint32_t> values;
};

}  // namespace

Trace trace_point(const Texture& texture, const vm::ParameterValues& parameters, const std::string& source,
                  const std::array<float, 3>& point, const TraceOptions& options) {
  const ir::Program& program = texture.program();
  std::vector<Executed> executed;
  bool truncated = false;
  vm::ExecOptions exec;
  exec.max_iterations = options.max_iterations;
  exec.trace = [&](std::size_t pc, std::span<const std::uint32_t> dst) {
    if (executed.size() >= options.max_steps * 8) {
      truncated = true;
      return;
    }
    executed.push_back({pc, std::vector<std::uint32_t>(dst.begin(), dst.end())});
  };
  vm::ScalarExecutor executor(texture.executable(), parameters, exec);
  float px = point[0], py = point[1], pz = point[2], nz = 1.0f;
  vm::ShadingBatch batch;
  batch.count = 1;
  batch.P[0] = &px, batch.P[1] = &py, batch.P[2] = &pz;
  const float zero = 0.0f;
  batch.N[0] = &zero, batch.N[1] = &zero, batch.N[2] = &nz;
  batch.uv[0] = &px, batch.uv[1] = &py;
  batch.time = options.time;
  Trace trace;
  float rgba[4], opacity = 1.0f;
  vm::OutputBatch out;
  for (int c = 0; c < 4; ++c) out.color[c] = &rgba[c];
  out.opacity = &opacity;
  executor.run(batch, out);
  trace.color = {rgba[0], rgba[1], rgba[2], rgba[3] * opacity};

  // Declared types by name, for assignments to variables declared earlier.
  const std::vector<std::string> lines = source_lines(source);
  const std::regex declaration(R"(^(?:const\s+|uniform\s+|in\s+|out\s+|varying\s+|highp\s+|mediump\s+|lowp\s+)*((?:[ib]?vec[234])|float|int|bool|mat[234])\s+([A-Za-z_]\w*)\s*(=|;|\[))");
  const std::regex assignment(R"(^([A-Za-z_]\w*)((?:\.[xyzwrgbastpq]+)?)\s*([-+*/]?=)[^=])");
  std::map<std::string, int> declared;
  for (const std::string& text : lines) {
    std::smatch m;
    if (std::regex_search(text, m, declaration)) declared[m[2]] = components_of(m[1]);
  }

  // Consecutive instructions of one line are one step.
  for (std::size_t i = 0; i < executed.size();) {
    const int line = static_cast<int>(program.code[executed[i].pc].loc.line);
    std::size_t j = i;
    while (j < executed.size() && static_cast<int>(program.code[executed[j].pc].loc.line) == line) ++j;
    if (line <= 0 || static_cast<std::size_t>(line) > lines.size()) {
      i = j;
      continue;
    }
    TraceStep step;
    step.line = line;
    step.text = lines[static_cast<std::size_t>(line - 1)];
    int components = 0;
    std::smatch m;
    if (std::regex_search(step.text, m, declaration) && m[3] == "=") {
      step.target = m[2];
      components = components_of(m[1]);
    } else if (std::regex_search(step.text, m, assignment)) {
      step.target = std::string(m[1]) + std::string(m[2]);
      components = m[2].length() > 1 ? static_cast<int>(m[2].length()) - 1
                                     : (declared.count(m[1]) ? declared[m[1]] : 1);
    }
    // The value: the last instruction's results when it has enough of them (a call returning a
    // vector), else the first result of each of the last `components` instructions (a vector
    // computed component by component).
    std::size_t last = j - 1;
    while (last > i && executed[last].values.empty()) --last;
    // A condition (if, while, for): its comparison, the first truth value computed on the line
    // (what follows are the masks of the branches).
    static const std::regex condition(R"(^(\}\s*)?(else\s+)?(if|while|for)\b)");
    if (step.target.empty() && std::regex_search(step.text, condition))
      for (std::size_t k = i; k < j; ++k)
        if (!executed[k].values.empty() && program.regs[program.code[executed[k].pc].dst[0]].type == ir::Type::Bool) {
          last = k;
          components = 1;
          break;
        }
    const Executed& e = executed[last];
    const ir::Instruction& in = program.code[e.pc];
    const std::size_t want = components > 0 ? static_cast<std::size_t>(components) : e.values.size();
    if (e.values.size() >= want) {
      for (std::size_t k = 0; k < want && k < e.values.size(); ++k)
        step.values.push_back(format_value(e.values[k], program.regs[in.dst[k]].type));
    } else {
      std::vector<std::string> picked;
      for (std::size_t k = j; k-- > i && picked.size() < want;)
        if (!executed[k].values.empty())
          picked.push_back(format_value(executed[k].values[0], program.regs[program.code[executed[k].pc].dst[0]].type));
      step.values.assign(picked.rbegin(), picked.rend());
    }
    if (step.values.empty()) {  // jumps and labels: nothing computed
      i = j;
      continue;
    }
    trace.steps.push_back(std::move(step));
    if (trace.steps.size() >= options.max_steps) {
      truncated = true;
      break;
    }
    i = j;
  }
  trace.truncated = truncated;
  return trace;
}

std::string format_trace(const Trace& trace) {
  std::size_t width = 0;
  for (const TraceStep& s : trace.steps) width = std::max(width, std::min<std::size_t>(s.text.size(), 60));
  std::ostringstream out;
  for (const TraceStep& s : trace.steps) {
    std::string text = s.text.size() > 60 ? s.text.substr(0, 57) + "..." : s.text;
    char number[16];
    std::snprintf(number, sizeof number, "%5d | ", s.line);
    out << number << text << std::string(width - text.size() + 2, ' ');
    if (!s.values.empty()) {
      out << (s.target.empty() ? "->" : s.target + " =") << " ";
      if (s.values.size() == 1) out << s.values[0];
      else {
        out << "(";
        for (std::size_t k = 0; k < s.values.size(); ++k) out << (k ? ", " : "") << s.values[k];
        out << ")";
      }
    }
    out << "\n";
  }
  if (trace.truncated) out << "      ... (the trace stops here: the point ran longer)\n";
  char colour[128];
  std::snprintf(colour, sizeof colour, "colour: %.6g %.6g %.6g %.6g\n", static_cast<double>(trace.color[0]),
                static_cast<double>(trace.color[1]), static_cast<double>(trace.color[2]), static_cast<double>(trace.color[3]));
  out << colour;
  return out.str();
}

}  // namespace proctex::texture
