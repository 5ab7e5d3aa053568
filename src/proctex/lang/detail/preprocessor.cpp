#include "proctex/lang/detail/preprocessor.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>

#include "proctex/lang/detail/pp_expression.h"
#include "proctex/lang/detail/scanner.h"

namespace proctex::lang::detail {

namespace {

// Macro expansions beyond this many are an error (a macro that expands exponentially even
// without producing tokens, such as one whose body is empty).
constexpr std::size_t kMaxExpansions = 4 * kMaxTokens;

// GLSL words that PTL does not support; an error rather than a confusing "not declared".
constexpr std::array<std::string_view, 13> kUnsupportedWords = {
    "uint",   "uvec2", "uvec3",   "uvec4", "sampler3D", "samplerCube",
    "switch", "case",  "default", "goto",  "attribute", "double",    "isampler2D"};

// Extensions whose features PTL has anyway, so that enabling them changes nothing.
constexpr std::array<std::string_view, 2> kHarmlessExtensions = {"GL_OES_standard_derivatives",
                                                                 "GL_EXT_shader_texture_lod"};

struct Macro {
  bool function_like = false;
  std::vector<std::string_view> params;
  std::vector<Token> body;
};

// A token on its way through expansion, with the macros it must not expand again (its hide
// set, Prosser's algorithm): the macros whose expansion produced it.
struct PpToken {
  Token token;
  std::vector<std::string_view> hidden;
  bool is_hidden(std::string_view name) const {
    return std::find(hidden.begin(), hidden.end(), name) != hidden.end();
  }
};

// Tokens to read before the scanner's (or, for an argument's pre-expansion, instead of it),
// the next one at the back.
using PendingStack = std::vector<PpToken>;

struct Conditional {
  SourceLoc loc;            // of its #if, #ifdef or #ifndef
  bool enclosing_active;    // the group around it is being compiled
  bool active = false;      // this branch is being compiled
  bool taken = false;       // a branch of it has been compiled
  bool else_seen = false;
};

class Preprocessor {
 public:
  Preprocessor(std::string_view source, std::vector<Diagnostic>& diagnostics)
      : source_(source), scanner_(source), diags_(diagnostics) {
    lookahead_ = scanner_.next();
  }

  std::vector<Token> run() {
    PendingStack pending;
    while (!overflow_) {
      std::optional<PpToken> next = next_token(pending, true);
      if (!next) break;
      if (next->token.kind == Tok::End) break;
      output(next->token);
    }
    for (const Conditional& c : conditionals_) error(c.loc, "#if without #endif");
    Token end;
    end.kind = Tok::End;
    end.loc = lookahead_.token.loc;
    out_.push_back(end);
    return std::move(out_);
  }

 private:
  // ---- reading ----

  // The next raw token from the scanner; its problems are reported when `report`.
  Token take_raw(bool report) {
    ScannedToken t = std::move(lookahead_);
    lookahead_ = scanner_.next();
    if (report)
      for (Diagnostic& d : t.errors) diags_.push_back(std::move(d));
    return t.token;
  }

  bool active() const { return conditionals_.empty() || conditionals_.back().active; }

  // The next token to compile, with directives run and skipped groups left out; macros are
  // expanded when `expand`. From `pending` first; from the scanner only when `from_scanner`.
  // Nothing at the end of an argument list's pending tokens.
  std::optional<PpToken> next_token(PendingStack& pending, bool from_scanner, bool expand = true) {
    while (true) {
      PpToken t;
      if (!pending.empty()) {
        t = std::move(pending.back());
        pending.pop_back();
      } else if (!from_scanner) {
        return std::nullopt;
      } else {
        const bool directive = lookahead_.token.kind == Tok::Hash && lookahead_.token.starts_line;
        if (directive) {
          run_directive(take_raw(true));
          continue;
        }
        if (lookahead_.token.kind == Tok::End) return PpToken{take_raw(true), {}};
        const bool compiling = active();
        t.token = take_raw(compiling);
        if (!compiling || t.token.kind == Tok::Invalid) continue;
        if (t.token.kind == Tok::Hash) {
          error(t.token.loc, "'#' must start a preprocessor directive at the beginning of a line");
          continue;
        }
      }
      if (expand && t.token.kind == Tok::Identifier && !t.is_hidden(t.token.text) && expand_macro(t, pending, from_scanner))
        continue;
      return t;
    }
  }

  // ---- macro expansion ----

  // Replaces the use `use` of a macro by its expansion, pushed onto `pending`; false when `use`
  // names no macro, or a function-like one not followed by '(' (then it is an identifier).
  bool expand_macro(const PpToken& use, PendingStack& pending, bool from_scanner) {
    const std::string_view name = use.token.text;
    if (std::optional<Token> value = builtin_value(use.token)) {
      pending.push_back(PpToken{*value, use.hidden});
      return true;
    }
    const auto it = macros_.find(name);
    if (it == macros_.end()) return false;
    const Macro& macro = it->second;
    if (++expansions_ > kMaxExpansions) {
      if (!overflow_) error(use.token.loc, "macro expansion is too large");
      overflow_ = true;
      return true;
    }
    std::vector<PpToken> replacement;
    std::vector<std::string_view> hidden = use.hidden;
    hidden.push_back(name);
    if (!macro.function_like) {
      for (Token body : macro.body) {
        body.loc = use.token.loc;
        replacement.push_back(PpToken{body, hidden});
      }
    } else {
      if (!next_is_lparen(pending, from_scanner)) return false;
      std::optional<std::vector<std::vector<PpToken>>> args = arguments(use.token, macro, pending, from_scanner);
      if (!args) return true;
      for (const Token& body : macro.body) {
        const auto param = body.kind == Tok::Identifier
                               ? std::find(macro.params.begin(), macro.params.end(), body.text)
                               : macro.params.end();
        if (param == macro.params.end()) {
          Token at_use = body;
          at_use.loc = use.token.loc;
          replacement.push_back(PpToken{at_use, hidden});
          continue;
        }
        // The argument, fully expanded first (as C does), keeps its own positions.
        for (PpToken arg : (*args)[static_cast<std::size_t>(param - macro.params.begin())]) {
          arg.hidden.insert(arg.hidden.end(), hidden.begin(), hidden.end());
          replacement.push_back(std::move(arg));
        }
      }
    }
    for (auto r = replacement.rbegin(); r != replacement.rend(); ++r) pending.push_back(std::move(*r));
    return true;
  }

  // Whether the next token (without reading it) is '(': in `pending`, else from the scanner
  // (across newlines, as C allows; not across a directive).
  bool next_is_lparen(const PendingStack& pending, bool from_scanner) const {
    if (!pending.empty()) return pending.back().token.kind == Tok::LParen;
    return from_scanner && active() && lookahead_.token.kind == Tok::LParen;
  }

  // The arguments of a function-like macro's use, each fully macro-expanded; the '(' is next.
  // Nothing, with an error, for a wrong count or a missing ')'.
  std::optional<std::vector<std::vector<PpToken>>> arguments(const Token& use, const Macro& macro,
                                                             PendingStack& pending, bool from_scanner) {
    next_token(pending, from_scanner, false);  // the '('
    std::vector<std::vector<PpToken>> raw(1);
    int depth = 0;
    while (true) {
      if (from_scanner && pending.empty() && lookahead_.token.kind == Tok::Hash && lookahead_.token.starts_line) {
        error(use.loc, "the arguments of macro '" + std::string(use.text) + "' run into a directive (a ')' is missing)");
        return std::nullopt;
      }
      std::optional<PpToken> t = next_token(pending, from_scanner, false);
      if (!t || t->token.kind == Tok::End) {
        error(use.loc, "the arguments of macro '" + std::string(use.text) + "' have no closing ')'");
        return std::nullopt;
      }
      const Tok kind = t->token.kind;
      if (kind == Tok::RParen && depth == 0) break;
      if (kind == Tok::Comma && depth == 0) {
        raw.emplace_back();
        continue;
      }
      if (kind == Tok::LParen) ++depth;
      if (kind == Tok::RParen) --depth;
      raw.back().push_back(std::move(*t));
    }
    if (raw.size() == 1 && raw[0].empty() && macro.params.empty()) raw.clear();  // F()
    if (raw.size() != macro.params.size()) {
      error(use.loc, "macro '" + std::string(use.text) + "' takes " + std::to_string(macro.params.size()) +
                         " argument" + (macro.params.size() == 1 ? "" : "s") + ", but " +
                         std::to_string(raw.size()) + " were given");
      return std::nullopt;
    }
    std::vector<std::vector<PpToken>> expanded;
    for (std::vector<PpToken>& arg : raw) {
      PendingStack stack(arg.rbegin(), arg.rend());
      std::vector<PpToken> out;
      while (std::optional<PpToken> t = next_token(stack, false)) out.push_back(std::move(*t));
      expanded.push_back(std::move(out));
    }
    return expanded;
  }

  // __LINE__, __FILE__, __VERSION__, GL_ES and GL_FRAGMENT_PRECISION_HIGH as integer tokens
  // spelled as the name (so that messages quote what was written).
  std::optional<Token> builtin_value(const Token& use) const {
    std::int64_t value = 0;
    const std::string_view name = use.text;
    if (name == "__LINE__") value = static_cast<std::int64_t>(use.loc.line) + line_offset_;
    else if (name == "__FILE__") value = file_number_;
    else if (name == "__VERSION__") value = version_;
    else if (name == "GL_ES" && es_) value = 1;
    else if (name == "GL_FRAGMENT_PRECISION_HIGH" && es_) value = 1;
    else return std::nullopt;
    Token t = use;
    t.kind = Tok::IntLiteral;
    t.int_value = value;
    return t;
  }

  bool is_builtin(std::string_view name) const {
    return name == "__LINE__" || name == "__FILE__" || name == "__VERSION__" ||
           ((name == "GL_ES" || name == "GL_FRAGMENT_PRECISION_HIGH") && es_);
  }

  bool is_defined(std::string_view name) const { return macros_.count(name) > 0 || is_builtin(name); }

  // ---- directives ----

  // The tokens of the directive's line after `#`, with their problems reported when `report`.
  std::vector<Token> directive_line(bool report) {
    std::vector<Token> line;
    while (lookahead_.token.kind != Tok::End && !lookahead_.token.starts_line) {
      Token t = take_raw(report);
      if (t.kind != Tok::Invalid) line.push_back(t);
    }
    return line;
  }

  void run_directive(const Token& hash) {
    const bool compiling = active();
    std::vector<Token> line = directive_line(compiling);
    if (line.empty()) return;  // the null directive
    const Token& name = line[0];
    const std::string_view directive = name.kind == Tok::Identifier || name.kind == Tok::KwIf ||
                                               name.kind == Tok::KwElse
                                           ? name.text
                                           : std::string_view{};
    const std::vector<Token> args(line.begin() + 1, line.end());
    if (directive == "if" || directive == "ifdef" || directive == "ifndef") {
      directive_seen_ = true;
      return open_conditional(hash, directive, args);
    }
    if (directive == "elif") return elif(hash, args);
    if (directive == "else") return else_branch(hash, args);
    if (directive == "endif") return endif(hash, args);
    if (!compiling) return;  // other directives in a skipped group are not run
    if (directive != "version") directive_seen_ = true;
    if (directive == "define") return define(hash, args);
    if (directive == "undef") return undef(hash, args);
    if (directive == "version") return version(hash, args);
    if (directive == "extension") return extension(hash, args);
    if (directive == "error") return error(hash.loc, "#error" + (args.empty() ? std::string() : ": " + raw_text(args)));
    if (directive == "line") return line_directive(hash, args);
    if (directive == "pragma") return;  // #pragma optimize(on), debug(...), STDGL ...: nothing to do
    if (directive.empty()) return error(name.loc, "expected a directive name after '#'");
    error(hash.loc, "unknown preprocessor directive '#" + std::string(directive) + "'");
  }

  // The source text from the first to the last token, as written.
  std::string raw_text(const std::vector<Token>& tokens) const {
    const char* first = tokens.front().text.data();
    const char* last = tokens.back().text.data() + tokens.back().text.size();
    if (first >= source_.data() && last <= source_.data() + source_.size() && first <= last)
      return std::string(first, last);
    std::string text;
    for (const Token& t : tokens) text += (text.empty() ? "" : " ") + std::string(t.text);
    return text;
  }

  // The name after #define, #undef, #ifdef or #ifndef; nothing, with an error, when there is none.
  std::optional<Token> macro_name(const Token& hash, std::string_view directive, const std::vector<Token>& args) {
    if (args.empty() || args[0].kind != Tok::Identifier) {
      error(args.empty() ? hash.loc : args[0].loc, "expected a macro name after '#" + std::string(directive) + "'");
      return std::nullopt;
    }
    return args[0];
  }

  void define(const Token& hash, const std::vector<Token>& args) {
    const std::optional<Token> name = macro_name(hash, "define", args);
    if (!name) return;
    if (name->text.starts_with("GL_") || is_builtin(name->text))
      return error(name->loc, "'" + std::string(name->text) + "' is reserved: a macro name may not start with GL_ or be a predefined one");
    Macro macro;
    std::size_t body = 1;
    // A '(' right after the name, with no space, starts the parameter list.
    if (args.size() > 1 && args[1].kind == Tok::LParen && args[1].loc.line == name->loc.line &&
        args[1].loc.column == name->loc.column + name->text.size()) {
      macro.function_like = true;
      std::size_t i = 2;
      while (true) {
        if (i < args.size() && args[i].kind == Tok::RParen && macro.params.empty()) break;
        if (i >= args.size() || args[i].kind != Tok::Identifier)
          return error(i < args.size() ? args[i].loc : name->loc, "expected a parameter name in macro '" + std::string(name->text) + "'");
        if (std::find(macro.params.begin(), macro.params.end(), args[i].text) != macro.params.end())
          return error(args[i].loc, "parameter '" + std::string(args[i].text) + "' appears twice");
        macro.params.push_back(args[i].text);
        ++i;
        if (i < args.size() && args[i].kind == Tok::Comma) {
          ++i;
          continue;
        }
        if (i < args.size() && args[i].kind == Tok::RParen) break;
        return error(i < args.size() ? args[i].loc : name->loc, "expected ',' or ')' in the parameters of macro '" + std::string(name->text) + "'");
      }
      body = i + 1;
    }
    for (std::size_t i = body; i < args.size(); ++i) {
      if (args[i].kind == Tok::Hash)
        return error(args[i].loc, "'#' and '##' are not operators in GLSL (a macro body cannot use them)");
      macro.body.push_back(args[i]);
    }
    if (const auto old = macros_.find(name->text); old != macros_.end() && !same_definition(old->second, macro))
      return error(name->loc, "macro '" + std::string(name->text) + "' is defined again differently (#undef it first)");
    macros_[name->text] = std::move(macro);
  }

  static bool same_definition(const Macro& a, const Macro& b) {
    if (a.function_like != b.function_like || a.params != b.params || a.body.size() != b.body.size()) return false;
    for (std::size_t i = 0; i < a.body.size(); ++i)
      if (a.body[i].text != b.body[i].text) return false;
    return true;
  }

  void undef(const Token& hash, const std::vector<Token>& args) {
    const std::optional<Token> name = macro_name(hash, "undef", args);
    if (!name) return;
    if (name->text.starts_with("GL_") || is_builtin(name->text))
      return error(name->loc, "'" + std::string(name->text) + "' is predefined and cannot be undefined");
    if (args.size() > 1) warning(args[1].loc, "extra tokens after '#undef " + std::string(name->text) + "' are ignored");
    macros_.erase(name->text);
  }

  void open_conditional(const Token& hash, std::string_view directive, const std::vector<Token>& args) {
    Conditional c;
    c.loc = hash.loc;
    c.enclosing_active = active();
    if (c.enclosing_active) {
      if (directive == "if") {
        c.active = condition(hash, args);
      } else {
        const std::optional<Token> name = macro_name(hash, directive, args);
        c.active = name && (is_defined(name->text) == (directive == "ifdef"));
      }
      c.taken = c.active;
    }
    conditionals_.push_back(c);
  }

  void elif(const Token& hash, const std::vector<Token>& args) {
    if (conditionals_.empty()) return error(hash.loc, "#elif without #if");
    Conditional& c = conditionals_.back();
    if (c.else_seen) return error(hash.loc, "#elif after #else");
    c.active = false;
    if (c.enclosing_active && !c.taken) {
      c.active = condition(hash, args);
      c.taken = c.active;
    }
  }

  void else_branch(const Token& hash, const std::vector<Token>& args) {
    if (conditionals_.empty()) return error(hash.loc, "#else without #if");
    Conditional& c = conditionals_.back();
    if (c.else_seen) return error(hash.loc, "#else after #else");
    if (!args.empty() && c.enclosing_active) warning(args[0].loc, "extra tokens after '#else' are ignored");
    c.else_seen = true;
    c.active = c.enclosing_active && !c.taken;
    c.taken = true;
  }

  void endif(const Token& hash, const std::vector<Token>& args) {
    if (conditionals_.empty()) return error(hash.loc, "#endif without #if");
    if (!args.empty() && conditionals_.back().enclosing_active) warning(args[0].loc, "extra tokens after '#endif' are ignored");
    conditionals_.pop_back();
  }

  // A #if or #elif condition: `defined NAME` and `defined(NAME)` first, then macros, then the value.
  bool condition(const Token& hash, const std::vector<Token>& args) {
    std::vector<PpToken> replaced;
    for (std::size_t i = 0; i < args.size(); ++i) {
      if (args[i].kind != Tok::Identifier || args[i].text != "defined") {
        replaced.push_back(PpToken{args[i], {}});
        continue;
      }
      const bool paren = i + 1 < args.size() && args[i + 1].kind == Tok::LParen;
      const std::size_t at = i + (paren ? 2 : 1);
      if (at >= args.size() || args[at].kind != Tok::Identifier || (paren && (at + 1 >= args.size() || args[at + 1].kind != Tok::RParen))) {
        error(args[i].loc, "expected 'defined NAME' or 'defined(NAME)'");
        return false;
      }
      Token value = args[i];
      value.kind = Tok::IntLiteral;
      value.int_value = is_defined(args[at].text) ? 1 : 0;
      replaced.push_back(PpToken{value, {}});
      i = at + (paren ? 1 : 0);
    }
    PendingStack stack(replaced.rbegin(), replaced.rend());
    std::vector<Token> expanded;
    while (std::optional<PpToken> t = next_token(stack, false)) expanded.push_back(t->token);
    const std::optional<std::int32_t> value = evaluate_condition(expanded, hash.loc, diags_);
    return value && *value != 0;
  }

  void version(const Token& hash, const std::vector<Token>& args) {
    if (any_output_ || version_seen_ || directive_seen_)
      return error(hash.loc, "#version must come first, before anything but comments and white space");
    version_seen_ = true;
    if (args.empty() || args[0].kind != Tok::IntLiteral) return error(hash.loc, "expected a version number after '#version'");
    const std::int64_t number = args[0].int_value;
    const std::string_view profile = args.size() > 1 ? args[1].text : std::string_view{};
    if (args.size() > 2) return error(args[2].loc, "unexpected '" + std::string(args[2].text) + "' after the #version");
    if (number == 100 && profile.empty()) {
      version_ = 100;
    } else if (number == 300 && profile == "es") {
      version_ = 300;
    } else if (number >= 110 && number <= 460 && number != 300 && (profile.empty() || profile == "core" || profile == "compatibility")) {
      version_ = static_cast<int>(number);  // desktop GLSL: read as far as PTL's GLSL ES syntax goes
      es_ = false;
    } else {
      error(args[0].loc, "#version " + std::to_string(number) + (profile.empty() ? "" : " " + std::string(profile)) +
                             " is not supported (give 100, 300 es, or a desktop version 110 to 460)");
    }
  }

  void extension(const Token& hash, const std::vector<Token>& args) {
    if (args.size() != 3 || args[0].kind != Tok::Identifier || args[1].kind != Tok::Colon || args[2].kind != Tok::Identifier)
      return error(hash.loc, "expected '#extension NAME : require|enable|warn|disable'");
    const std::string_view name = args[0].text, behaviour = args[2].text;
    if (behaviour != "require" && behaviour != "enable" && behaviour != "warn" && behaviour != "disable")
      return error(args[2].loc, "unknown extension behaviour '" + std::string(behaviour) + "' (give require, enable, warn or disable)");
    if (name == "all") {
      if (behaviour == "require" || behaviour == "enable")
        error(args[2].loc, "'#extension all' takes only warn or disable");
      return;
    }
    if (std::find(kHarmlessExtensions.begin(), kHarmlessExtensions.end(), name) != kHarmlessExtensions.end()) return;
    if (behaviour == "require") return error(args[0].loc, "extension '" + std::string(name) + "' is not supported");
    if (behaviour != "disable") warning(args[0].loc, "extension '" + std::string(name) + "' is not supported; ignored");
  }

  // #line LINE [FILE]: __LINE__ is LINE on the next line; diagnostics keep the file's own lines.
  void line_directive(const Token& hash, const std::vector<Token>& args) {
    PendingStack stack;
    for (auto a = args.rbegin(); a != args.rend(); ++a) stack.push_back(PpToken{*a, {}});
    std::vector<Token> expanded;
    while (std::optional<PpToken> t = next_token(stack, false)) expanded.push_back(t->token);
    if (expanded.empty() || expanded.size() > 2 || expanded[0].kind != Tok::IntLiteral ||
        (expanded.size() == 2 && expanded[1].kind != Tok::IntLiteral))
      return error(hash.loc, "expected '#line LINE' or '#line LINE FILE' with integers");
    line_offset_ = expanded[0].int_value - static_cast<std::int64_t>(hash.loc.line) - 1;
    if (expanded.size() == 2) file_number_ = expanded[1].int_value;
  }

  // ---- output ----

  void output(const Token& token) {
    if (token.kind == Tok::Identifier &&
        std::find(kUnsupportedWords.begin(), kUnsupportedWords.end(), token.text) != kUnsupportedWords.end())
      error(token.loc, "'" + std::string(token.text) + "' is not supported in PTL");
    if (out_.size() >= kMaxTokens) {
      if (!overflow_) error(token.loc, "the program has too many tokens");
      overflow_ = true;
      return;
    }
    any_output_ = true;
    out_.push_back(token);
  }

  void error(SourceLoc loc, std::string message) {
    diags_.push_back(Diagnostic{Severity::Error, loc, std::move(message)});
  }
  void warning(SourceLoc loc, std::string message) {
    diags_.push_back(Diagnostic{Severity::Warning, loc, std::move(message)});
  }

  std::string_view source_;
  Scanner scanner_;
  ScannedToken lookahead_;
  std::vector<Diagnostic>& diags_;
  std::unordered_map<std::string_view, Macro> macros_;
  std::vector<Conditional> conditionals_;
  std::vector<Token> out_;
  std::size_t expansions_ = 0;
  bool overflow_ = false;
  bool any_output_ = false;
  bool version_seen_ = false;
  bool directive_seen_ = false;  // a directive other than #version has run (#version must be first)
  int version_ = 100;  // GLSL ES: a shader without #version is version 1.00
  bool es_ = true;
  std::int64_t line_offset_ = 0;  // __LINE__ minus the physical line, after #line
  std::int64_t file_number_ = 0;
};

}  // namespace

std::vector<Token> preprocess(std::string_view source, std::vector<Diagnostic>& diagnostics) {
  return Preprocessor(source, diagnostics).run();
}

}  // namespace proctex::lang::detail
