#include "proctex/base/cpu.h"

#include <gtest/gtest.h>

namespace proctex {

TEST(Cpu, ActiveIsaCanBeForcedButNotAboveWhatTheCpuHas) {
  const Isa best = detect_isa();
  EXPECT_EQ(set_active_isa(Isa::Generic), Isa::Generic);
  EXPECT_EQ(active_isa(), Isa::Generic);
  EXPECT_EQ(set_active_isa(Isa::Avx512), best);
  EXPECT_EQ(isa_name(Isa::Avx2), "avx2");
}

}  // namespace proctex
