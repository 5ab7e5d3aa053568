#include "proctex/lang/detail/token.h"

namespace proctex::lang::detail {

std::string_view spelling(Tok kind) {
  switch (kind) {
    case Tok::End: return "end of file";
    case Tok::Identifier: return "identifier";
    case Tok::IntLiteral: return "integer literal";
    case Tok::FloatLiteral: return "floating-point literal";
    case Tok::Invalid: return "invalid token";
#define PROCTEX_LANG_TOK_CASE(id, text) \
  case Tok::id: return text;
      PROCTEX_LANG_PUNCTUATORS(PROCTEX_LANG_TOK_CASE) PROCTEX_LANG_KEYWORDS(PROCTEX_LANG_TOK_CASE)
#undef PROCTEX_LANG_TOK_CASE
  }
  return "?";
}

std::string describe(Tok kind) {
  if (kind == Tok::End || kind == Tok::Identifier || kind == Tok::IntLiteral ||
      kind == Tok::FloatLiteral)
    return std::string(spelling(kind));
  return "'" + std::string(spelling(kind)) + "'";
}

bool is_type_keyword(Tok kind) {
  return kind >= Tok::KwVoid && kind <= Tok::KwSampler2D;
}

bool is_ignored_qualifier(Tok kind) {
  return is_precision_qualifier(kind) || kind == Tok::KwInvariant || kind == Tok::KwFlat ||
         kind == Tok::KwSmooth || kind == Tok::KwCentroid;
}

bool is_precision_qualifier(Tok kind) {
  return kind == Tok::KwHighp || kind == Tok::KwMediump || kind == Tok::KwLowp;
}

Tok compound_base(Tok op) {
  switch (op) {
    case Tok::PlusAssign: return Tok::Plus;
    case Tok::MinusAssign: return Tok::Minus;
    case Tok::StarAssign: return Tok::Star;
    case Tok::SlashAssign: return Tok::Slash;
    case Tok::PercentAssign: return Tok::Percent;
    case Tok::AmpAssign: return Tok::Amp;
    case Tok::PipeAssign: return Tok::Pipe;
    case Tok::CaretAssign: return Tok::Caret;
    case Tok::ShlAssign: return Tok::Shl;
    case Tok::ShrAssign: return Tok::Shr;
    default: return Tok::End;
  }
}

}  // namespace proctex::lang::detail
