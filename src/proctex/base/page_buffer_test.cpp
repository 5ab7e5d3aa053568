#include "proctex/base/page_buffer.h"

#include <gtest/gtest.h>

#include <cstdint>

namespace proctex {
namespace {

TEST(PageBuffer, StartsZeroedAndHoldsWhatIsWritten) {
  for (std::size_t count : {std::size_t{1}, std::size_t{1000}, std::size_t{3} << 20}) {
    PageBuffer<float> buffer(count);
    ASSERT_EQ(buffer.size(), count);
    for (std::size_t i = 0; i < count; i += 4093) EXPECT_EQ(buffer[i], 0.0f);
    EXPECT_EQ(buffer[count - 1], 0.0f);
    buffer[count - 1] = 2.5f;
    EXPECT_EQ(buffer[count - 1], 2.5f);
  }
}

TEST(PageBuffer, LargeBuffersAreHugePageAligned) {
  PageBuffer<float> buffer(std::size_t{1} << 20);  // 4 MiB
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(buffer.data()) % (std::uintptr_t{2} << 20), 0u);
}

TEST(PageBuffer, MovesOwnership) {
  PageBuffer<int> a(10);
  a[3] = 7;
  PageBuffer<int> b = std::move(a);
  EXPECT_EQ(a.data(), nullptr);
  EXPECT_EQ(a.size(), 0u);
  EXPECT_EQ(b[3], 7);
  PageBuffer<int> c;
  EXPECT_EQ(c.size(), 0u);
  c = std::move(b);
  EXPECT_EQ(c[3], 7);
}

}  // namespace
}  // namespace proctex
