#include <gtest/gtest.h>

#include "proctex/lang/compiler.h"
#include "vm_constant_evaluator.h"
#include "proctex/lang/detail/lexer.h"
#include "proctex/lang/detail/parser.h"

namespace proctex::lang::detail {
namespace {

std::vector<Diagnostic> parse_errors(std::string_view source, TranslationUnit* out = nullptr) {
  std::vector<Diagnostic> diags;
  const auto tokens = lex(source, diags);
  TranslationUnit unit = parse(tokens, diags);
  if (out) *out = std::move(unit);
  return diags;
}

TEST(Parser, Declarations) {
  TranslationUnit unit;
  const auto diags = parse_errors(
      "precision highp float;\nuniform vec3 A, B = vec3(1);\nstruct S { float a; vec2 b[2]; };\n"
      "float f(in float x, out vec2 y);\nvoid main() { S s; s.a = 1.0; }",
      &unit);
  ASSERT_TRUE(diags.empty()) << diags[0].message;
  ASSERT_EQ(unit.items.size(), 4u);
  EXPECT_EQ(unit.items[0].var->vars.size(), 2u);
  EXPECT_EQ(unit.items[0].var->storage, Storage::Uniform);
  EXPECT_TRUE(unit.items[0].var->vars[1].init != nullptr);
  EXPECT_EQ(unit.items[1].struct_decl->name, "S");
  EXPECT_EQ(unit.items[2].function->params[1].dir, ParamDir::Out);
  EXPECT_TRUE(unit.items[2].function->body == nullptr);
  EXPECT_EQ(unit.items[3].function->body->stmts.size(), 2u);
}

TEST(Parser, PrecedenceAndAssociativity) {
  TranslationUnit unit;
  ASSERT_TRUE(parse_errors("void main() { x = a + b * c - d; y = p ? q : r ? s : t; }", &unit).empty());
  const Stmt& body = *unit.items[0].function->body;
  const Expr& assign = *body.stmts[0]->expr;
  ASSERT_EQ(assign.kind, ExprKind::Assign);
  const Expr& minus = *assign.args[1];
  EXPECT_EQ(minus.op, Tok::Minus);
  EXPECT_EQ(minus.args[0]->op, Tok::Plus);
  EXPECT_EQ(minus.args[0]->args[1]->op, Tok::Star);
  const Expr& ternary = *body.stmts[1]->expr->args[1];
  EXPECT_EQ(ternary.kind, ExprKind::Ternary);
  EXPECT_EQ(ternary.args[2]->kind, ExprKind::Ternary);
}

TEST(Parser, MissingSemicolon) {
  const auto diags = parse_errors("void main() {\n  float x = 1.0\n  x = 2.0;\n  x = x + 1.0\n}");
  ASSERT_EQ(diags.size(), 2u);
  EXPECT_EQ(diags[0].message, "expected ';' after declaration, got 'x'");
  EXPECT_EQ(diags[0].loc.line, 3u);
  EXPECT_EQ(diags[0].loc.column, 3u);
  EXPECT_EQ(diags[1].message, "expected ';' after expression, got '}'");
  EXPECT_EQ(diags[1].loc.line, 5u);
  EXPECT_EQ(diags[1].loc.column, 1u);
}

TEST(Parser, RecoversAndReportsEveryError) {
  const auto diags = parse_errors(
      "float a = ;\nvoid main() {\n  if (x) { y = (1 + ; }\n  z = 3 +* 2;\n  else w;\n}\nfloat b = 2.0;");
  ASSERT_EQ(diags.size(), 4u);
  EXPECT_EQ(diags[0].message, "expected an expression, got ';'");
  EXPECT_EQ(diags[0].loc.line, 1u);
  EXPECT_EQ(diags[0].loc.column, 11u);
  EXPECT_EQ(diags[1].loc.line, 3u);
  EXPECT_EQ(diags[2].loc.line, 4u);
  EXPECT_EQ(diags[2].message, "expected an expression, got '*'");
  EXPECT_EQ(diags[3].message, "'else' without a previous 'if'");
}

TEST(Parser, DeepNestingIsAnErrorNotACrash) {
  std::string deep = "void main() { float x = ";
  for (int i = 0; i < 100000; ++i) deep += "(";
  deep += "1.0";
  const auto diags = parse_errors(deep);
  ASSERT_FALSE(diags.empty());
  EXPECT_NE(diags[0].message.find("nests too deeply"), std::string::npos);

  std::string chain = "void main() { float x = 1.0";
  for (int i = 0; i < 100000; ++i) chain += " + 1.0";
  chain += "; }";
  const auto chain_diags = parse_errors(chain);
  ASSERT_FALSE(chain_diags.empty());
  EXPECT_NE(chain_diags[0].message.find("nests too deeply"), std::string::npos);

  std::string blocks = "void main() ";
  for (int i = 0; i < 5000; ++i) blocks += "{ if (true) ";
  EXPECT_FALSE(parse_errors(blocks).empty());
}

TEST(Parser, GarbageNeverHangs) {
  // Every prefix of a real program, and a few byte soups: errors, no crash, no hang.
  const std::string program =
      "uniform vec2 S = vec2(0.3, 0.15);\nvarying vec3 P;\nfloat f(inout float a) { a *= 2.0; "
      "return a; }\nvoid main() { for (int i = 0; i < 3; i++) { if (P.x > 0.5) break; } "
      "gl_FragColor = vec4(fbm(P), S, 1.0); }";
  for (std::size_t n = 0; n <= program.size(); ++n) (void)compile(program.substr(0, n), "prefix", testing::vm_constant_evaluator());
  std::uint32_t state = 12345;
  const std::string alphabet = "(){}[];,.=+-*/<>!&|^?:#0123456789abcxyz \n\tvecfloatifforreturnin";
  for (int round = 0; round < 200; ++round) {
    std::string soup;
    for (int i = 0; i < 200; ++i) {
      state = state * 1664525u + 1013904223u;
      soup += alphabet[(state >> 8) % alphabet.size()];
    }
    (void)compile(soup, "soup", testing::vm_constant_evaluator());
    (void)compile(program.substr(0, program.size() / 2) + soup, "mixed", testing::vm_constant_evaluator());
  }
  SUCCEED();
}

}  // namespace
}  // namespace proctex::lang::detail
