#pragma once
// A PNG encoder that uses every core. libpng writes one zlib stream on one thread, and at its
// default level that took four times as long as baking the image. Here the rows are cut into
// strips of a fixed size (so the file does not depend on the thread count); each strip's rows
// are filtered (libpng's heuristic: per row, the filter whose output has the least sum of
// absolute values) and deflated on its own, ending in a full flush, which resets the dictionary
// and aligns to a byte, so the strips' outputs join into one valid zlib stream (pigz's method);
// their Adler-32 checksums are combined.
#include <cstdint>
#include <vector>

namespace proctex::image::detail {

// zlib level 5: within 5% of libpng's default level 6 in size, at about twice its speed.
inline constexpr int kPngLevel = 5;

// The whole PNG file for 8-bit samples (width * height * channels, row-major, interleaved; 1 to
// 4 channels: grey, grey and alpha, RGB, RGBA), on up to `threads` threads (0: all).
std::vector<std::uint8_t> encode_png(const std::uint8_t* samples, int width, int height, int channels,
                                     int threads = 0, int level = kPngLevel);

}  // namespace proctex::image::detail
