#pragma once
// The largest image any reader accepts: 2^28 samples (width x height x channels, 1 GiB of
// floats: 16384x16384 grey, 8192x8192 RGBA) and 65536 pixels a side, more than any exemplar,
// start image or map needs. A header claiming more is an error before anything is allocated:
// 285 hostile bytes (a TIFF 5963784 pixels wide, found by the image fuzzer) otherwise made
// OpenImageIO allocate 4.5 GB to read them.
#include <cstddef>
#include <cstdint>

namespace proctex::image::detail {

inline constexpr std::uint64_t kMaxReadSamples = std::uint64_t{1} << 28;
inline constexpr std::uint64_t kMaxReadSide = std::uint64_t{1} << 16;
// The largest side read a band of rows at a time (image_rows.h), for conversion to tiles.
inline constexpr int kMaxStreamedSide = 1 << 18;

// Whether the sides are within kMaxReadSide and width x height x channels within kMaxReadSamples.
inline bool readable_size(std::uint64_t width, std::uint64_t height, std::uint64_t channels) {
  if (width == 0 || height == 0 || channels == 0) return false;
  return width <= kMaxReadSide && height <= kMaxReadSide && channels <= kMaxReadSamples / (width * height);
}

}  // namespace proctex::image::detail
