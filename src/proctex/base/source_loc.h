#pragma once
// A position in a source file (1-based line and column; 0 means unknown). Carried from the PTL
// source through the IR so that run-time errors (a loop over its budget) can name the line.
#include <cstdint>

namespace proctex {

struct SourceLoc {
  std::uint32_t line = 0;
  std::uint32_t column = 0;
};

}  // namespace proctex
