#include "proctex/lang/detail/lexer.h"

#include <gtest/gtest.h>

namespace proctex::lang::detail {
namespace {

std::vector<Token> lex_ok(std::string_view source) {
  std::vector<Diagnostic> diags;
  auto tokens = lex(source, diags);
  EXPECT_TRUE(diags.empty()) << diags[0].message;
  return tokens;
}

TEST(Lexer, TokensWithPositions) {
  const auto t = lex_ok("vec3 x = 1.5e1 + 0x10;\n  y <<= 2;");
  ASSERT_EQ(t.size(), 12u);
  EXPECT_EQ(t[0].kind, Tok::KwVec3);
  EXPECT_EQ(t[1].kind, Tok::Identifier);
  EXPECT_EQ(t[1].text, "x");
  EXPECT_EQ(t[3].kind, Tok::FloatLiteral);
  EXPECT_DOUBLE_EQ(t[3].float_value, 15.0);
  EXPECT_EQ(t[5].kind, Tok::IntLiteral);
  EXPECT_EQ(t[5].int_value, 16);
  EXPECT_EQ(t[7].loc.line, 2u);
  EXPECT_EQ(t[7].loc.column, 3u);
  EXPECT_EQ(t[8].kind, Tok::ShlAssign);
  EXPECT_EQ(t.back().kind, Tok::End);
}

TEST(Lexer, CommentsAndFloatForms) {
  const auto t = lex_ok("/* a\n b */ .5 // c\n 2. 3e-2 1.0f 017");
  ASSERT_EQ(t.size(), 6u);
  EXPECT_DOUBLE_EQ(t[0].float_value, 0.5);
  EXPECT_EQ(t[0].loc.line, 2u);
  EXPECT_DOUBLE_EQ(t[1].float_value, 2.0);
  EXPECT_DOUBLE_EQ(t[2].float_value, 0.03);
  EXPECT_DOUBLE_EQ(t[3].float_value, 1.0);
  EXPECT_EQ(t[4].int_value, 15);  // octal
}

TEST(Lexer, Errors) {
  std::vector<Diagnostic> diags;
  lex("float a = 1;\n  @ $\n/* never closed", diags);
  ASSERT_EQ(diags.size(), 3u);
  EXPECT_EQ(diags[0].message, "unexpected character '@'");
  EXPECT_EQ(diags[0].loc.line, 2u);
  EXPECT_EQ(diags[0].loc.column, 3u);
  EXPECT_EQ(diags[2].message, "unterminated comment");
  EXPECT_EQ(diags[2].loc.line, 3u);
  EXPECT_EQ(diags[2].loc.column, 1u);
}

TEST(Lexer, NumberErrors) {
  std::vector<Diagnostic> diags;
  lex("1abc 3000000000 08 1u", diags);
  ASSERT_EQ(diags.size(), 4u);
  EXPECT_EQ(diags[0].message, "invalid suffix 'abc' on numeric literal");
  EXPECT_EQ(diags[1].message, "integer literal is too large");
  EXPECT_EQ(diags[2].message, "invalid digit '8' in octal literal");
  EXPECT_EQ(diags[3].message, "unsigned integers are not supported in PTL");
}

TEST(Lexer, Preprocessor) {
  const auto t = lex_ok("#version 300 es\n#define SCALE 2.0 * K\n#define K 3\nSCALE;\n#undef K\nK");
  ASSERT_EQ(t.size(), 6u);
  EXPECT_EQ(t[0].kind, Tok::FloatLiteral);
  EXPECT_EQ(t[0].loc.line, 4u);
  EXPECT_EQ(t[1].kind, Tok::Star);
  EXPECT_EQ(t[2].kind, Tok::IntLiteral);
  EXPECT_EQ(t[4].kind, Tok::Identifier);  // K after #undef
}

TEST(Lexer, PreprocessorErrors) {
  std::vector<Diagnostic> diags;
  const auto t = lex("float a; # define\n#ifdef X\n#define F(x) x\n# define\nA", diags);
  ASSERT_EQ(diags.size(), 2u);
  EXPECT_EQ(diags[0].message, "'#' must start a preprocessor directive at the beginning of a line");
  EXPECT_EQ(diags[0].loc.line, 1u);
  EXPECT_EQ(diags[0].loc.column, 10u);
  EXPECT_EQ(diags[1].message, "#if without #endif");
  EXPECT_EQ(diags[1].loc.line, 2u);
  // float a ; define, then the skipped #ifdef X group, then the end.
  ASSERT_EQ(t.size(), 5u);
}

TEST(Lexer, MacrosDoNotExpandThemselves) {
  // A's body names A: that A stays an identifier (its hide set holds A), so A expands once.
  const auto t = lex_ok("#define A A B\n#define F(x) F(x) + x\nA F(1)");
  std::vector<std::string_view> text;
  for (const Token& token : t) text.push_back(token.text);
  EXPECT_EQ(text, (std::vector<std::string_view>{"A", "B", "F", "(", "1", ")", "+", "1", ""}));
  EXPECT_EQ(t[0].loc.line, 3u);   // body tokens: at the use
  EXPECT_EQ(t[4].loc.column, 5u);  // argument tokens: where they are written
}

TEST(Lexer, SkippedGroupsReportNothing) {
  const auto t = lex_ok("#if 0\n@ $ 08 1u sampler2D /* */\n#bogus\n#endif\nx");
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t[0].text, "x");
}

TEST(Lexer, ExponentialMacrosStop) {
  std::string source;
  for (int i = 0; i < 30; ++i)
    source += "#define M" + std::to_string(i + 1) + " M" + std::to_string(i) + " M" +
              std::to_string(i) + "\n";
  source += "M30";
  std::vector<Diagnostic> diags;
  const auto t = lex(source, diags);
  ASSERT_FALSE(diags.empty());
  EXPECT_EQ(diags[0].message, "the program has too many tokens");
}

}  // namespace
}  // namespace proctex::lang::detail
