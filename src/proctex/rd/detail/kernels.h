#pragma once
// The row kernels of the built-in models, compiled once per instruction set
// (kernels_{generic,avx2,avx512}.cpp) and chosen at run time by proctex::active_isa().
#include "proctex/base/cpu.h"
#include "proctex/rd/detail/rows.h"

namespace proctex::rd::detail {

struct TuringConstants {
  float s = 0.0f;      // reaction speed
  float alpha = 0.0f;  // Turk's 16; beta is per cell (ReactRow::cell[0])
};

struct MeinhardtConstants {
  float p1 = 0.0f, p2 = 0.0f, p3 = 0.0f;
  float rate = 0.0f;  // the autocatalysis constant (0.01), times the per-cell factor cell[0]
};

struct GrayScottConstants {
  float feed = 0.0f, kill = 0.0f;
};

struct RowKernels {
  void (*diffuse)(const DiffuseRow&);
  void (*turing)(const ReactRow&, const TuringConstants&);
  void (*meinhardt)(const ReactRow&, const MeinhardtConstants&);
  void (*gray_scott)(const ReactRow&, const GrayScottConstants&);
  void (*diffuse_cells)(const DiffuseCells&);
};

const RowKernels& row_kernels(Isa isa);

}  // namespace proctex::rd::detail
