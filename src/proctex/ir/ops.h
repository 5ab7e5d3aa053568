#pragma once
// The VM's instruction set, listed once. Every register holds one 32-bit component per lane
// (float, int or bool), so vectors, matrices, arrays and structs are scalarised by the front end
// and each op below is one scalar operation applied lane by lane. The enum, the text names, the
// operand signatures used by the verifier, printer and assembler all come from this table.
//
// Columns: identifier, text name, destination types, source types, flags.
// Type letters: f float, i int, b bool (stored as 0 or 1), x any (all x of one instruction share
// a type), '*' a variable number of operands described by the op's own rule (see program.h).
// Flags: kPure (no effect but its destinations: foldable when its sources are constant, removable
// when its destinations are unused), kLaneCross (reads other lanes: dFdx/dFdy), kControl.
#include <cstdint>
#include <optional>
#include <string_view>

namespace proctex::ir {

// clang-format off
#define PROCTEX_IR_OPS(X)                                                  \
  /* moves and constants */                                                \
  X(Mov,        "mov",        "x",  "x",    kPure)                         \
  X(Sel,        "sel",        "x",  "bxx",  kPure)  /* b ? x1 : x2 */      \
  X(Const,      "const",      "x",  "",     kPure)  /* imm bits */         \
  /* float arithmetic */                                                   \
  X(FAdd,       "fadd",       "f",  "ff",   kPure)                         \
  X(FSub,       "fsub",       "f",  "ff",   kPure)                         \
  X(FMul,       "fmul",       "f",  "ff",   kPure)                         \
  X(FDiv,       "fdiv",       "f",  "ff",   kPure)                         \
  X(FMod,       "fmod",       "f",  "ff",   kPure)  /* GLSL x - y floor(x/y) */ \
  X(FMin,       "fmin",       "f",  "ff",   kPure)                         \
  X(FMax,       "fmax",       "f",  "ff",   kPure)                         \
  X(FNeg,       "fneg",       "f",  "f",    kPure)                         \
  X(FAbs,       "fabs",       "f",  "f",    kPure)                         \
  X(FSign,      "fsign",      "f",  "f",    kPure)                         \
  X(Floor,      "floor",      "f",  "f",    kPure)                         \
  X(Ceil,       "ceil",       "f",  "f",    kPure)                         \
  X(Fract,      "fract",      "f",  "f",    kPure)                         \
  X(Trunc,      "trunc",      "f",  "f",    kPure)                         \
  X(Round,      "round",      "f",  "f",    kPure)  /* half away from 0 */ \
  X(RoundEven,  "roundeven",  "f",  "f",    kPure)                         \
  X(Sqrt,       "sqrt",       "f",  "f",    kPure)                         \
  X(InvSqrt,    "inversesqrt","f",  "f",    kPure)                         \
  X(Exp,        "exp",        "f",  "f",    kPure)                         \
  X(Exp2,       "exp2",       "f",  "f",    kPure)                         \
  X(Log,        "log",        "f",  "f",    kPure)                         \
  X(Log2,       "log2",       "f",  "f",    kPure)                         \
  X(Pow,        "pow",        "f",  "ff",   kPure)                         \
  X(Sin,        "sin",        "f",  "f",    kPure)                         \
  X(Cos,        "cos",        "f",  "f",    kPure)                         \
  X(Tan,        "tan",        "f",  "f",    kPure)                         \
  X(Asin,       "asin",       "f",  "f",    kPure)                         \
  X(Acos,       "acos",       "f",  "f",    kPure)                         \
  X(Atan,       "atan",       "f",  "f",    kPure)                         \
  X(Atan2,      "atan2",      "f",  "ff",   kPure)  /* atan(y, x) */       \
  X(Sinh,       "sinh",       "f",  "f",    kPure)                         \
  X(Cosh,       "cosh",       "f",  "f",    kPure)                         \
  X(Tanh,       "tanh",       "f",  "f",    kPure)                         \
  X(Asinh,      "asinh",      "f",  "f",    kPure)                         \
  X(Acosh,      "acosh",      "f",  "f",    kPure)                         \
  X(Atanh,      "atanh",      "f",  "f",    kPure)                         \
  X(Step,       "step",       "f",  "ff",   kPure)  /* step(edge, x) */    \
  X(Mix,        "mix",        "f",  "fff",  kPure)  /* a(1-t) + b t */     \
  X(Clamp,      "clamp",      "f",  "fff",  kPure)  /* min(max(x,lo),hi) */\
  X(Smoothstep, "smoothstep", "f",  "fff",  kPure)                         \
  /* texture building blocks (noise/building_blocks.h) */                  \
  X(Pulse,      "pulse",      "f",  "fff",  kPure)  /* pulse(a, b, x) */   \
  X(Boxstep,    "boxstep",    "f",  "fff",  kPure)                         \
  X(Bias,       "bias",       "f",  "ff",   kPure)  /* bias(b, x) */       \
  X(Gain,       "gain",       "f",  "ff",   kPure)  /* gain(g, x) */       \
  X(GammaCorrect,"gammacorrect","f","ff",   kPure)  /* (gamma, x) */       \
  X(FilteredStep,"filteredstep","f","fff",  kPure)  /* (edge, x, width) */ \
  X(FilteredPulse,"filteredpulse","f","ffff",kPure) /* (a, b, x, width) */ \
  X(IsNan,      "isnan",      "b",  "f",    kPure)                         \
  X(IsInf,      "isinf",      "b",  "f",    kPure)                         \
  /* float comparisons */                                                  \
  X(FEq,        "feq",        "b",  "ff",   kPure)                         \
  X(FNe,        "fne",        "b",  "ff",   kPure)                         \
  X(FLt,        "flt",        "b",  "ff",   kPure)                         \
  X(FLe,        "fle",        "b",  "ff",   kPure)                         \
  X(FGt,        "fgt",        "b",  "ff",   kPure)                         \
  X(FGe,        "fge",        "b",  "ff",   kPure)                         \
  /* int arithmetic (two's complement, wrapping; x/0 and x%0 give 0) */    \
  X(IAdd,       "iadd",       "i",  "ii",   kPure)                         \
  X(ISub,       "isub",       "i",  "ii",   kPure)                         \
  X(IMul,       "imul",       "i",  "ii",   kPure)                         \
  X(IDiv,       "idiv",       "i",  "ii",   kPure)  /* truncating */       \
  X(IMod,       "imod",       "i",  "ii",   kPure)  /* C remainder */      \
  X(IMin,       "imin",       "i",  "ii",   kPure)                         \
  X(IMax,       "imax",       "i",  "ii",   kPure)                         \
  X(INeg,       "ineg",       "i",  "i",    kPure)                         \
  X(IAbs,       "iabs",       "i",  "i",    kPure)                         \
  X(ISign,      "isign",      "i",  "i",    kPure)                         \
  X(IAnd,       "iand",       "i",  "ii",   kPure)                         \
  X(IOr,        "ior",        "i",  "ii",   kPure)                         \
  X(IXor,       "ixor",       "i",  "ii",   kPure)                         \
  X(INot,       "inot",       "i",  "i",    kPure)                         \
  X(IShl,       "ishl",       "i",  "ii",   kPure)  /* count taken mod 32 */\
  X(IShr,       "ishr",       "i",  "ii",   kPure)  /* arithmetic */       \
  X(IEq,        "ieq",        "b",  "ii",   kPure)                         \
  X(INe,        "ine",        "b",  "ii",   kPure)                         \
  X(ILt,        "ilt",        "b",  "ii",   kPure)                         \
  X(ILe,        "ile",        "b",  "ii",   kPure)                         \
  X(IGt,        "igt",        "b",  "ii",   kPure)                         \
  X(IGe,        "ige",        "b",  "ii",   kPure)                         \
  /* bool */                                                               \
  X(BAnd,       "band",       "b",  "bb",   kPure)                         \
  X(BOr,        "bor",        "b",  "bb",   kPure)                         \
  X(BXor,       "bxor",       "b",  "bb",   kPure)                         \
  X(BAndNot,    "bandnot",    "b",  "bb",   kPure)  /* a and not b */      \
  X(BNot,       "bnot",       "b",  "b",    kPure)                         \
  X(BEq,        "beq",        "b",  "bb",   kPure)                         \
  /* conversions */                                                        \
  X(IToF,       "itof",       "f",  "i",    kPure)                         \
  X(FToI,       "ftoi",       "i",  "f",    kPure)  /* truncate; NaN->0, saturating */ \
  X(BToF,       "btof",       "f",  "b",    kPure)                         \
  X(BToI,       "btoi",       "i",  "b",    kPure)                         \
  X(FToB,       "ftob",       "b",  "f",    kPure)  /* x != 0 */           \
  X(IToB,       "itob",       "b",  "i",    kPure)                         \
  X(FBits,      "fbits",      "i",  "f",    kPure)  /* floatBitsToInt */   \
  X(BitsF,      "bitsf",      "f",  "i",    kPure)  /* intBitsToFloat */   \
  /* derivatives over a 2x2 pixel quad (0 when the batch has no quads) */  \
  X(DFdx,       "dfdx",       "f",  "f",    kLaneCross)                    \
  X(DFdy,       "dfdy",       "f",  "f",    kLaneCross)                    \
  /* the noise library and splines (operand rules in program.h) */         \
  X(Noise,      "noise",      "*",  "*",    kPure)                         \
  X(Spline,     "spline",     "*",  "*",    kPure)                         \
  /* image textures: imm is the slot and the mode (program.h, TextureMode) */ \
  X(Texture,    "texture",    "*",  "*",    kLaneCross)                    \
  /* control flow (see program.h for the mask conventions) */              \
  X(Label,      "label",      "",   "",     kControl) /* imm: label id */  \
  X(Jump,       "jmp",        "",   "",     kControl) /* imm: label id */  \
  X(BranchNone, "br_none",    "",   "b",    kControl) /* jump if no active lane is true */ \
  X(BranchAny,  "br_any",     "",   "b",    kControl) /* jump if some active lane is true */ \
  X(LoopBegin,  "loop_begin", "",   "",     kControl) /* imm: loop id; zero its counter */ \
  X(LoopTick,   "loop_tick",  "",   "",     kControl) /* imm: loop id; count, fail over budget */
// clang-format on

enum class Op : std::uint8_t {
#define PROCTEX_IR_ENUM(id, text, dst, src, flags) id,
  PROCTEX_IR_OPS(PROCTEX_IR_ENUM)
#undef PROCTEX_IR_ENUM
};

enum OpFlags : std::uint8_t { kPure = 1, kLaneCross = 2, kControl = 4 };

struct OpInfo {
  std::string_view name;
  std::string_view dst_types;  // one letter per destination, or "*"
  std::string_view src_types;  // one letter per source, or "*"
  std::uint8_t flags;
};

const OpInfo& op_info(Op op);
std::optional<Op> parse_op(std::string_view name);
inline constexpr int kOpCount = 0
#define PROCTEX_IR_COUNT(id, text, dst, src, flags) +1
    PROCTEX_IR_OPS(PROCTEX_IR_COUNT)
#undef PROCTEX_IR_COUNT
    ;

}  // namespace proctex::ir
