#include "proctex/base/cpu.h"

#include <atomic>
#include <cstdlib>
#include <string>

namespace proctex {
namespace {

bool supported(Isa isa) {
#if defined(__x86_64__) || defined(__i386__)
  switch (isa) {
    case Isa::Generic:
      return true;
    case Isa::Avx2:
      return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") &&
             __builtin_cpu_supports("bmi2");
    case Isa::Avx512:
      return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
             __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512vl") &&
             __builtin_cpu_supports("avx512vbmi") &&
             supported(Isa::Avx2);
  }
  return false;
#else
  return isa == Isa::Generic;
#endif
}

Isa clamp_to_supported(Isa isa) {
  while (!supported(isa)) isa = static_cast<Isa>(static_cast<int>(isa) - 1);
  return isa;
}

Isa initial_isa() {
  Isa best = detect_isa();
  if (const char* env = std::getenv("PROCTEX_ISA")) {
    std::string name(env);
    if (name == "generic") return Isa::Generic;
    if (name == "avx2") return clamp_to_supported(Isa::Avx2);
    if (name == "avx512") return clamp_to_supported(Isa::Avx512);
  }
  return best;
}

std::atomic<Isa>& active() {
  static std::atomic<Isa> isa{initial_isa()};
  return isa;
}

}  // namespace

std::string_view isa_name(Isa isa) {
  switch (isa) {
    case Isa::Generic:
      return "generic";
    case Isa::Avx2:
      return "avx2";
    case Isa::Avx512:
      return "avx512";
  }
  return "unknown";
}

Isa detect_isa() { return clamp_to_supported(Isa::Avx512); }

Isa active_isa() { return active().load(std::memory_order_relaxed); }

Isa set_active_isa(Isa isa) {
  Isa chosen = clamp_to_supported(isa);
  active().store(chosen, std::memory_order_relaxed);
  return chosen;
}

}  // namespace proctex
