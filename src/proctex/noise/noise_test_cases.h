// Test-only helpers shared by the parameterised noise property tests (noise_*_test.cpp): the
// plain case type, and the CamelCase names the case tables build gtest names from. Each test
// file still chooses its own cases; only the spelling of their names lives here.
#pragma once

#include <ostream>
#include <string>

#include "proctex/noise/noise.h"

namespace proctex::noise::test_cases {

// One parameter of a TEST_P: its gtest name suffix, the spec, and the dimension count. Files
// whose cases carry more derive their own Case from this one (aggregate initialisation still
// lists name, spec, dims, then the new fields) and give it its own PrintTo: gtest's generic
// printer would otherwise win over this base-class overload.
struct Case {
  std::string name;
  NoiseSpec spec;
  int dims = 2;
};

// gtest prints a failing parameter (and --gtest_list_tests its GetParam()) with this instead of
// its bytes; found by argument-dependent lookup.
inline void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

inline std::string dims_name(int dims) { return std::to_string(dims) + "D"; }

// CamelCase names for case names ("White", "ValueLinear", ...). basis_name() and
// fractal_name() (noise_spec.h) give the lower-case command-line spellings instead.
inline const char* name_of(Basis basis) {
  switch (basis) {
    case Basis::White: return "White";
    case Basis::Value: return "Value";
    case Basis::ValueLinear: return "ValueLinear";
    case Basis::Gradient: return "Gradient";
    case Basis::ValueGradient: return "ValueGradient";
    case Basis::Simplex: return "Simplex";
    case Basis::Cellular: return "Cellular";
  }
  return "?";
}

inline const char* name_of(CellReturn cell) {
  switch (cell) {
    case CellReturn::F1: return "F1";
    case CellReturn::F2: return "F2";
    case CellReturn::F2MinusF1: return "F2MinusF1";
    case CellReturn::CellId: return "CellId";
  }
  return "?";
}

inline const char* name_of(Metric metric) {
  switch (metric) {
    case Metric::Euclidean: return "Euclidean";
    case Metric::Manhattan: return "Manhattan";
    case Metric::Chebyshev: return "Chebyshev";
  }
  return "?";
}

inline const char* name_of(Fractal kind) {
  switch (kind) {
    case Fractal::None: return "None";
    case Fractal::Fbm: return "Fbm";
    case Fractal::Turbulence: return "Turbulence";
    case Fractal::Ridged: return "Ridged";
    case Fractal::Hybrid: return "Hybrid";
  }
  return "?";
}

inline constexpr CellReturn kCellReturns[] = {CellReturn::F1, CellReturn::F2,
                                              CellReturn::F2MinusF1, CellReturn::CellId};
inline constexpr Metric kMetrics[] = {Metric::Euclidean, Metric::Manhattan, Metric::Chebyshev};
// The fractal kinds other than None.
inline constexpr Fractal kFractalKinds[] = {Fractal::Fbm, Fractal::Turbulence, Fractal::Ridged,
                                            Fractal::Hybrid};

// A cellular basis with the given return and metric, everything else at its default.
inline NoiseSpec cellular_spec(CellReturn cell, Metric metric) {
  NoiseSpec spec;
  spec.basis.basis = Basis::Cellular;
  spec.basis.cell = cell;
  spec.basis.metric = metric;
  return spec;
}

// "Cellular" + return + metric + dims, e.g. CellularF2MinusF1Manhattan3D.
inline std::string cellular_case_name(CellReturn cell, Metric metric, int dims) {
  return std::string("Cellular") + name_of(cell) + name_of(metric) + dims_name(dims);
}

}  // namespace proctex::noise::test_cases
