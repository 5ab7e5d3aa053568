#include "proctex/image/color.h"

#include <gtest/gtest.h>

namespace proctex::image {
namespace {

TEST(Luminance, WeightsRgbByRec709) {
  Image rgb(2, 1, 3);
  rgb.at(0, 0, 0) = 1.0f;
  rgb.at(1, 0, 1) = 1.0f;
  rgb.at(1, 0, 2) = 1.0f;
  const Image grey = luminance(rgb);
  ASSERT_EQ(grey.channels, 1);
  EXPECT_FLOAT_EQ(grey.at(0, 0), 0.2126f);
  EXPECT_FLOAT_EQ(grey.at(1, 0), 0.7152f + 0.0722f);
}

TEST(Luminance, KeepsGreyChannelAndDropsAlpha) {
  Image grey_alpha(1, 1, 2);
  grey_alpha.at(0, 0, 0) = 0.25f;
  grey_alpha.at(0, 0, 1) = 0.5f;
  EXPECT_FLOAT_EQ(luminance(grey_alpha).at(0, 0), 0.25f);
}

}  // namespace
}  // namespace proctex::image
