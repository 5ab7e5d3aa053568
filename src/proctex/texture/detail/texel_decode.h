#pragma once
// An image pixel as an image texture's texel: grey becomes (g, g, g, 1), grey and alpha
// (g, g, g, a), RGB (r, g, b, 1); colour decoded from sRGB when asked, alpha always linear.
#include <cmath>

#include "proctex/base/srgb.h"

namespace proctex::texture::detail {

// False when a value is not finite (the texel is then unspecified).
inline bool decode_texel(const float* pixel, int channels, bool srgb, float* rgba) {
  float out[4] = {pixel[0], pixel[0], pixel[0], 1.0f};
  if (channels >= 3) out[1] = pixel[1], out[2] = pixel[2];
  if (channels == 2) out[3] = pixel[1];
  if (channels >= 4) out[3] = pixel[3];
  for (int k = 0; k < 4; ++k) {
    if (!std::isfinite(out[k])) return false;
    rgba[k] = srgb && k < 3 ? decode_srgb(out[k]) : out[k];
  }
  return true;
}

}  // namespace proctex::texture::detail
