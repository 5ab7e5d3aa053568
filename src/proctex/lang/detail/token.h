#pragma once
// Tokens of PTL (GLSL ES 3.00 fragment-shader syntax).
#include <cstdint>
#include <string>
#include <string_view>

#include "proctex/base/source_loc.h"

namespace proctex::lang::detail {

// clang-format off
#define PROCTEX_LANG_PUNCTUATORS(X)                                                   \
  X(LParen, "(") X(RParen, ")") X(LBracket, "[") X(RBracket, "]") X(LBrace, "{")     \
  X(RBrace, "}") X(Dot, ".") X(Comma, ",") X(Semicolon, ";") X(Colon, ":")           \
  X(Question, "?") X(Plus, "+") X(Minus, "-") X(Star, "*") X(Slash, "/")             \
  X(Percent, "%") X(PlusPlus, "++") X(MinusMinus, "--") X(Bang, "!") X(Tilde, "~")   \
  X(Less, "<") X(Greater, ">") X(LessEq, "<=") X(GreaterEq, ">=") X(EqEq, "==")      \
  X(BangEq, "!=") X(AmpAmp, "&&") X(PipePipe, "||") X(CaretCaret, "^^")              \
  X(Amp, "&") X(Pipe, "|") X(Caret, "^") X(Shl, "<<") X(Shr, ">>") X(Assign, "=")    \
  X(PlusAssign, "+=") X(MinusAssign, "-=") X(StarAssign, "*=") X(SlashAssign, "/=")  \
  X(PercentAssign, "%=") X(AmpAssign, "&=") X(PipeAssign, "|=") X(CaretAssign, "^=") \
  X(ShlAssign, "<<=") X(ShrAssign, ">>=") X(Hash, "#")

#define PROCTEX_LANG_KEYWORDS(X)                                                      \
  X(KwVoid, "void") X(KwBool, "bool") X(KwInt, "int") X(KwFloat, "float")            \
  X(KwVec2, "vec2") X(KwVec3, "vec3") X(KwVec4, "vec4")                              \
  X(KwIvec2, "ivec2") X(KwIvec3, "ivec3") X(KwIvec4, "ivec4")                        \
  X(KwBvec2, "bvec2") X(KwBvec3, "bvec3") X(KwBvec4, "bvec4")                        \
  X(KwMat2, "mat2") X(KwMat3, "mat3") X(KwMat4, "mat4")                              \
  X(KwMat2x2, "mat2x2") X(KwMat2x3, "mat2x3") X(KwMat2x4, "mat2x4")                  \
  X(KwMat3x2, "mat3x2") X(KwMat3x3, "mat3x3") X(KwMat3x4, "mat3x4")                  \
  X(KwMat4x2, "mat4x2") X(KwMat4x3, "mat4x3") X(KwMat4x4, "mat4x4")                  \
  X(KwSampler2D, "sampler2D")                                                        \
  X(KwStruct, "struct") X(KwConst, "const") X(KwUniform, "uniform") X(KwIn, "in")    \
  X(KwOut, "out") X(KwInout, "inout") X(KwVarying, "varying")                        \
  X(KwHighp, "highp") X(KwMediump, "mediump") X(KwLowp, "lowp")                      \
  X(KwPrecision, "precision") X(KwInvariant, "invariant") X(KwFlat, "flat")          \
  X(KwSmooth, "smooth") X(KwCentroid, "centroid") X(KwLayout, "layout")              \
  X(KwIf, "if") X(KwElse, "else") X(KwFor, "for") X(KwWhile, "while") X(KwDo, "do")  \
  X(KwBreak, "break") X(KwContinue, "continue") X(KwReturn, "return")                \
  X(KwDiscard, "discard") X(KwTrue, "true") X(KwFalse, "false")
// clang-format on

enum class Tok : std::uint8_t {
  End,
  Identifier,
  IntLiteral,
  FloatLiteral,
  Invalid,  // what the scanner could not read (its ScannedToken carries the error); never parsed
#define PROCTEX_LANG_TOK_ENUM(id, text) id,
  PROCTEX_LANG_PUNCTUATORS(PROCTEX_LANG_TOK_ENUM) PROCTEX_LANG_KEYWORDS(PROCTEX_LANG_TOK_ENUM)
#undef PROCTEX_LANG_TOK_ENUM
};

struct Token {
  Tok kind = Tok::End;
  SourceLoc loc;
  std::string_view text;      // the spelling (points into the source or a macro body)
  std::int64_t int_value = 0;  // IntLiteral
  double float_value = 0.0;    // FloatLiteral
  bool starts_line = false;    // the first token on its source line (the scanner's; for directives)
};

// "';'", "identifier", "'vec3'", "end of file": for messages.
std::string describe(Tok kind);
std::string_view spelling(Tok kind);
// The operator of a compound assignment: Plus for PlusAssign, ...; End for any other token.
Tok compound_base(Tok op);
bool is_type_keyword(Tok kind);
bool is_precision_qualifier(Tok kind);
// Qualifiers PTL accepts and ignores: precision (highp, ...) and interpolation (flat, ...).
bool is_ignored_qualifier(Tok kind);

}  // namespace proctex::lang::detail
