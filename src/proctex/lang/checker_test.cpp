// Type errors and every diagnostic of the checker, with message and position.
#include <gtest/gtest.h>

#include "proctex/lang/compiler.h"
#include "vm_constant_evaluator.h"

namespace proctex::lang {
namespace {

// The one error (or warning) of a program, as "line:col: message".
std::vector<std::string> diagnostics(const std::string& source, Severity severity = Severity::Error) {
  const CompileOutput out = compile(source, "t.ptl", testing::vm_constant_evaluator());
  std::vector<std::string> result;
  for (const Diagnostic& d : out.diagnostics)
    if (d.severity == severity)
      result.push_back(std::to_string(d.loc.line) + ":" + std::to_string(d.loc.column) + ": " +
                       d.message);
  if (severity == Severity::Error) {
    EXPECT_EQ(out.program.has_value(), result.empty());
  }
  return result;
}

std::string first_error(const std::string& body, const std::string& globals = "") {
  const auto errors = diagnostics(globals + "void main() {\n" + body + "\n  gl_FragColor = vec4(1.0);\n}\n");
  return errors.empty() ? "" : errors[0];
}

using Strings = std::vector<std::string>;

TEST(Checker, UndeclaredName) {
  EXPECT_EQ(first_error("  float x = foo + 1.0;"), "2:13: 'foo' was not declared in this scope");
  EXPECT_EQ(first_error("  float x = bar(1.0);"), "2:13: 'bar' was not declared in this scope");
}

// An undeclared texture input says how to declare it; an unknown function the nearest built-in.
TEST(Checker, UndeclaredNamesGetHints) {
  EXPECT_EQ(first_error("  vec3 q = P;"),
            "2:12: 'P' was not declared in this scope; it is a texture input: declare it with 'in vec3 P;' before its use");
  EXPECT_EQ(first_error("  vec2 q = uv;"),
            "2:12: 'uv' was not declared in this scope; it is a texture input: declare it with 'in vec2 uv;' before its use");
  EXPECT_EQ(first_error("  float t = time;"),
            "2:13: 'time' was not declared in this scope; it is a texture input: declare it with 'in float time;' before its use");
  EXPECT_EQ(first_error("  float n = nosie(1.0);"),
            "2:13: 'nosie' was not declared in this scope; did you mean the built-in 'noise'?");
  EXPECT_EQ(first_error("  float s = smoothstp(0.0, 1.0, 0.5);"),
            "2:13: 'smoothstp' was not declared in this scope; did you mean the built-in 'smoothstep'?");
  EXPECT_EQ(first_error("  float s = splin(0.5, 0.0, 1.0, 2.0, 3.0);"),
            "2:13: 'splin' was not declared in this scope; did you mean the built-in 'spline'?");
  EXPECT_EQ(first_error("  float s = xyzzy(1.0);"), "2:13: 'xyzzy' was not declared in this scope");
}

TEST(Checker, NoMatchingOverload) {
  EXPECT_EQ(first_error("  vec3 c = mix(vec3(0.0), vec2(1.0), 0.5);"),
            "2:12: no matching function for call to 'mix(vec3, vec2, float)'; candidates are: "
            "genType mix(genType, genType, genType), genType mix(genType, genType, float), "
            "genType mix(genType, genType, genBType)");
  EXPECT_EQ(first_error("  float s = smoothstep(0.0, 1.0);"),
            "2:13: wrong number of arguments to 'smoothstep': expected 3, got 2");
  EXPECT_EQ(first_error("  float n = noise(vec3(0.0), 1, 2);"),
            "2:13: wrong number of arguments to 'noise': expected 1 or 2, got 3");
  EXPECT_EQ(first_error("  float n = snoise(0.5);"),
            "2:13: 'snoise' is not defined in 1D; its coordinate must be a vec2, vec3 or vec4");
  EXPECT_EQ(first_error("  float n = spline(0.5, 1.0, 2.0, 3.0);"),
            "2:13: spline needs a parameter and at least 4 knots, got 3 knots");
}

TEST(Checker, UserOverloadsAndIntPromotion) {
  const std::string globals =
      "float f(float x) { return x; }\nint f(int x) { return x; }\nvec2 g(vec2 v) { return v; }\n";
  EXPECT_EQ(first_error("  int a = f(1); float b = f(1.0); vec2 c = g(ivec2(1)); float d = 2 * 0.5;",
                        globals),
            "");
  EXPECT_EQ(first_error("  vec3 c = g(vec3(1.0)).xyy;", globals),
            "5:12: no matching function for call to 'g(vec3)'; candidates are: vec2 g(vec2)");
}

TEST(Checker, Assignments) {
  EXPECT_EQ(first_error("  P = vec3(0.0);", "varying vec3 P;\n"), "3:3: cannot assign to input 'P'");
  EXPECT_EQ(first_error("  S.x += 1.0;", "uniform vec2 S;\n"), "3:3: cannot assign to uniform 'S'");
  EXPECT_EQ(first_error("  K = 2.0;", "const float K = 1.0;\n"), "3:3: cannot assign to constant 'K'");
  EXPECT_EQ(first_error("  vec3 v; v.xx = vec2(1.0);"), "2:13: the left side of '=' is not assignable");
  EXPECT_EQ(first_error("  float x; x = vec2(1.0);"), "2:14: cannot assign a value of type 'vec2' to 'float'");
  EXPECT_EQ(first_error("  int i = 1; i *= 2.5;"),
            "2:16: cannot apply '*=' to an int with a float operand");
}

TEST(Checker, Inputs) {
  EXPECT_EQ(diagnostics("varying mat3 Q;\nvoid main() { gl_FragColor = vec4(Q[0], 1.0); }"),
            Strings{"1:14: unknown input 'Q' of type mat3: a surface field input must be a float, vec2, "
                    "vec3 or vec4; the built-in inputs are P, N, uv, Pref, I, time, tile, C, Cd, MCposition"});
  EXPECT_EQ(diagnostics("in vec2 P;\nvoid main() { gl_FragColor = vec4(P, 0.0, 1.0); }"),
            Strings{"1:9: input 'P' must be declared as vec3, not vec2"});
  EXPECT_EQ(diagnostics("in vec4 MCposition;\nvoid main() { gl_FragColor = MCposition; }"),
            Strings{"1:9: input 'MCposition' must be declared as vec2 or vec3, not vec4"});
}

// A float or float vector input that is not built in is a surface field, supplied by name at run
// time.
TEST(Checker, SurfaceFields) {
  EXPECT_EQ(diagnostics("in float b;\nvarying float a;\nvoid main() { gl_FragColor = vec4(a, b, 0.0, 1.0); }"),
            Strings{});
  EXPECT_EQ(diagnostics("in vec3 color;\nin vec2 w;\nvoid main() { gl_FragColor = vec4(color * w.x, w.y); }"),
            Strings{});
  EXPECT_EQ(diagnostics("in int b;\nvoid main() { gl_FragColor = vec4(float(b)); }"),
            Strings{"1:8: unknown input 'b' of type int: a surface field input must be a float, vec2, vec3 or "
                    "vec4; the built-in inputs are P, N, uv, Pref, I, time, tile, C, Cd, MCposition"});
  EXPECT_EQ(diagnostics("in ivec3 b;\nvoid main() { gl_FragColor = vec4(float(b.x)); }")[0],
            "1:10: unknown input 'b' of type ivec3: a surface field input must be a float, vec2, vec3 or "
            "vec4; the built-in inputs are P, N, uv, Pref, I, time, tile, C, Cd, MCposition");
  EXPECT_EQ(diagnostics("in float b[2];\nvoid main() { gl_FragColor = vec4(b[0]); }")[0],
            "1:10: unknown input 'b' of type float[2]: a surface field input must be a float, vec2, vec3 or "
            "vec4; the built-in inputs are P, N, uv, Pref, I, time, tile, C, Cd, MCposition");
  EXPECT_EQ(diagnostics("in float gl_b;\nvoid main() { gl_FragColor = vec4(gl_b); }"),
            Strings{"1:10: 'gl_b' cannot name a surface field: names starting with 'gl_' are reserved"});
  EXPECT_EQ(first_error("  b = 1.0;", "in float b;\n"), "3:3: cannot assign to input 'b'");
}

TEST(Checker, SurfaceFieldNamesDoNotCollide) {
  EXPECT_EQ(diagnostics("uniform float b;\nin float b;\nvoid main() { gl_FragColor = vec4(b); }"),
            Strings{"2:10: redefinition of 'b'"});
  EXPECT_EQ(diagnostics("in float b;\nuniform float b;\nvoid main() { gl_FragColor = vec4(b); }"),
            Strings{"2:15: redefinition of 'b'"});
  EXPECT_EQ(diagnostics("in float b;\nvarying float b;\nvoid main() { gl_FragColor = vec4(b); }"),
            Strings{"2:15: redefinition of 'b'"});
  EXPECT_EQ(diagnostics("float b(float x) { return x; }\nin float b;\nvoid main() { gl_FragColor = vec4(1.0); }"),
            Strings{"2:10: surface field 'b' has the name of a function"});
  EXPECT_EQ(diagnostics("in float b;\nfloat b(float x) { return x; }\nvoid main() { gl_FragColor = vec4(b); }"),
            Strings{"2:7: 'b' is already declared as a variable or type"});
  EXPECT_EQ(diagnostics("struct S { float x; };\nin float S;\nvoid main() { gl_FragColor = vec4(1.0); }"),
            Strings{"2:10: surface field 'S' has the name of a struct"});
}

TEST(Checker, Outputs) {
  EXPECT_EQ(diagnostics("void main() { float x = 1.0; }"),
            Strings{"1:6: the program writes no colour output (gl_FragColor or an 'out vec3'/'out vec4')"});
  EXPECT_EQ(diagnostics("out vec4 c;\nout float Nout;\nvoid main() { c = vec4(1.0); }"),
            Strings{"2:11: output 'Nout' (the bumped normal) must be a vec3"});
}

TEST(Checker, Recursion) {
  EXPECT_EQ(diagnostics("float b(float x);\nfloat a(float x) { return b(x); }\nfloat b(float x) { "
                        "return a(x); }\nvoid main() { gl_FragColor = vec4(a(1.0)); }"),
            Strings{"1:7: recursion is not allowed: 'b' -> 'a' -> 'b'"});
}

TEST(Checker, TypeErrors) {
  EXPECT_EQ(first_error("  vec3 a = vec3(1.0) + vec2(1.0);"),
            "2:22: invalid operands to binary '+': 'vec3' and 'vec2'");
  EXPECT_EQ(first_error("  if (1.0) {}"), "2:7: the condition of 'if' must be a bool, not float");
  EXPECT_EQ(first_error("  vec2 v = vec2(1.0); float f = v.z;"), "2:35: invalid swizzle 'z' on 'vec2'");
  EXPECT_EQ(first_error("  vec3 v = vec3(1.0, 2.0);"),
            "2:12: not enough data for constructor 'vec3': it needs 3 components, got 2");
  EXPECT_EQ(first_error("  vec2 v = vec2(1.0, 2.0, 3.0);"), "2:27: too many arguments to constructor 'vec2'");
  EXPECT_EQ(first_error("  float a[3]; float b = a[3];"), "2:27: index 3 is out of range for 'float[3]'");
  EXPECT_EQ(first_error("  break;"), "2:3: 'break' outside of a loop");
  EXPECT_EQ(first_error("  float x = 1.0; float x = 2.0;"), "2:24: redefinition of 'x'");
  EXPECT_EQ(first_error("  float a[0];"), "2:11: array size must be greater than zero");
  EXPECT_EQ(first_error("  return 1.0;"), "2:10: 'return' with a value in a function returning void");
}

TEST(Checker, EveryErrorIsReportedInSourceOrder) {
  const auto errors = diagnostics(
      "uniform vec3 A;\nvoid main() {\n  a = 1.0;\n  vec2 v = vec3(1.0);\n  @\n  float x = ;\n"
      "  gl_FragColor = vec4(A, 1.0);\n}\n");
  EXPECT_EQ(errors, (Strings{"3:3: 'a' was not declared in this scope",
                             "4:12: cannot initialize 'v' of type 'vec2' with a value of type 'vec3'",
                             "5:3: unexpected character '@'",
                             "6:13: expected an expression, got ';'"}));
}

TEST(Checker, Warnings) {
  const std::string source =
      "uniform float Unused;\nuniform float Used;\nvoid main() {\n  float x;\n  float y = x + Used;\n"
      "  gl_FragColor = vec4(y);\n}\n";
  EXPECT_EQ(diagnostics(source, Severity::Warning),
            (Strings{"1:15: uniform 'Unused' is never used", "5:13: 'x' is read before it is written"}));
  CompileOptions quiet;
  quiet.warnings = false;
  EXPECT_TRUE(compile(source, "t.ptl", testing::vm_constant_evaluator(), quiet).diagnostics.empty());
  // An out argument is a write, not a read.
  EXPECT_TRUE(diagnostics("void main() {\n  float i; float f = modf(1.5, i);\n  gl_FragColor = vec4(f, i, 0.0, 1.0);\n}",
                          Severity::Warning)
                  .empty());
}

TEST(Checker, ConstantsAndArraySizes) {
  EXPECT_EQ(first_error("  const int N = 2 * 3 + 1; float a[N]; a[6] = 1.0; float b[] = float[](1.0, 2.0);"), "");
  EXPECT_EQ(first_error("  float x = 1.0; const float y = x;"),
            "2:34: the initializer of const 'y' must be a constant expression");
  EXPECT_EQ(diagnostics("uniform vec3 P0 = P;\nvarying vec3 P;\nvoid main() { gl_FragColor = vec4(P0, 1.0); }")[0],
            "1:19: 'P' was not declared in this scope; it is a texture input: declare it with 'in vec3 P;' before its use");
}

}  // namespace
}  // namespace proctex::lang
