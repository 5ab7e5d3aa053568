#pragma once
// Denormal floats as zero, for the scope of one object on one thread. Denormal arithmetic is
// slow on x86 (a microcode assist per operation), and neither decaying concentrations nor
// Embree's ray traversal needs it; Embree asks for this mode on every thread that traces.
#if defined(__x86_64__) || defined(__i386__)
#include <xmmintrin.h>
#endif

namespace proctex {

class FlushDenormals {
 public:
#if defined(__x86_64__) || defined(__i386__)
  FlushDenormals() : saved_(_mm_getcsr()) { _mm_setcsr(saved_ | kFlushToZero | kDenormalsAreZero); }
  ~FlushDenormals() { _mm_setcsr(saved_); }

 private:
  static constexpr unsigned kFlushToZero = 0x8000u, kDenormalsAreZero = 0x0040u;
  unsigned saved_;
#else
  FlushDenormals() = default;
#endif

 public:
  FlushDenormals(const FlushDenormals&) = delete;
  FlushDenormals& operator=(const FlushDenormals&) = delete;
};

}  // namespace proctex
