#include "proctex/image/detail/png_encode.h"

#include <zlib.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include "proctex/base/parallel.h"

namespace proctex::image::detail {
namespace {

// Filtered bytes per strip, about: small enough for both cores to share an image of a few
// megabytes, large enough that the flushes cost nothing measurable (0.1% of the size).
constexpr std::size_t kStripBytes = 256 * 1024;
// IDAT chunks of at most this many bytes (any size is valid; readers stream smaller ones).
constexpr std::size_t kChunkBytes = 1 << 20;

std::uint8_t paeth(std::uint8_t a, std::uint8_t b, std::uint8_t c) {
  const int p = a + b - c;
  const int pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  if (pa <= pb && pa <= pc) return a;
  return pb <= pc ? b : c;
}

// Filters one row (PNG's five filter types, chosen by libpng's heuristic: the least sum of the
// output bytes read as signed) into out[0] (the filter type) and out[1 .. row_bytes].
void filter_row(const std::uint8_t* row, const std::uint8_t* previous, std::size_t row_bytes, int bpp,
                std::uint8_t* out, std::vector<std::uint8_t>& trial) {
  trial.resize(5 * row_bytes);
  std::uint8_t* f[5];
  for (int t = 0; t < 5; ++t) f[t] = trial.data() + static_cast<std::size_t>(t) * row_bytes;
  const std::size_t step = static_cast<std::size_t>(bpp);
  for (std::size_t i = 0; i < row_bytes; ++i) {
    const std::uint8_t x = row[i];
    const std::uint8_t a = i >= step ? row[i - step] : 0;
    const std::uint8_t b = previous ? previous[i] : 0;
    const std::uint8_t c = previous && i >= step ? previous[i - step] : 0;
    f[0][i] = x;
    f[1][i] = static_cast<std::uint8_t>(x - a);
    f[2][i] = static_cast<std::uint8_t>(x - b);
    f[3][i] = static_cast<std::uint8_t>(x - ((a + b) >> 1));
    f[4][i] = static_cast<std::uint8_t>(x - paeth(a, b, c));
  }
  int best = 0;
  std::uint64_t best_sum = ~std::uint64_t{0};
  for (int t = 0; t < 5; ++t) {
    std::uint64_t sum = 0;
    for (std::size_t i = 0; i < row_bytes; ++i) sum += static_cast<std::uint64_t>(std::abs(static_cast<std::int8_t>(f[t][i])));
    if (sum < best_sum) best_sum = sum, best = t;
  }
  out[0] = static_cast<std::uint8_t>(best);
  std::memcpy(out + 1, f[best], row_bytes);
}

struct Strip {
  std::vector<std::uint8_t> deflated;
  uLong adler = 0;
  std::size_t length = 0;  // filtered bytes
};

void deflate_strip(const std::vector<std::uint8_t>& filtered, bool last, int level, Strip& strip) {
  z_stream z{};
  if (deflateInit2(&z, level, Z_DEFLATED, -15, 8, Z_DEFAULT_STRATEGY) != Z_OK)
    throw std::runtime_error("zlib: deflateInit2 failed");
  strip.deflated.resize(deflateBound(&z, static_cast<uLong>(filtered.size())) + 64);
  z.next_in = const_cast<Bytef*>(filtered.data());
  z.avail_in = static_cast<uInt>(filtered.size());
  z.next_out = strip.deflated.data();
  z.avail_out = static_cast<uInt>(strip.deflated.size());
  const int result = deflate(&z, last ? Z_FINISH : Z_FULL_FLUSH);
  const bool ok = last ? result == Z_STREAM_END : (result == Z_OK && z.avail_in == 0);
  strip.deflated.resize(strip.deflated.size() - z.avail_out);
  deflateEnd(&z);
  if (!ok) throw std::runtime_error("zlib: deflate failed");
  strip.adler = adler32(adler32(0, nullptr, 0), filtered.data(), static_cast<uInt>(filtered.size()));
  strip.length = filtered.size();
}

void put32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int s = 24; s >= 0; s -= 8) out.push_back(static_cast<std::uint8_t>(v >> s));
}

void put_chunk(std::vector<std::uint8_t>& out, const char (&type)[5], const std::uint8_t* data, std::size_t size) {
  put32(out, static_cast<std::uint32_t>(size));
  const std::size_t start = out.size();
  out.insert(out.end(), type, type + 4);
  out.insert(out.end(), data, data + size);
  put32(out, static_cast<std::uint32_t>(crc32(0, out.data() + start, static_cast<uInt>(size + 4))));
}

}  // namespace

std::vector<std::uint8_t> encode_png(const std::uint8_t* samples, int width, int height, int channels, int threads,
                                     int level) {
  const std::size_t row_bytes = static_cast<std::size_t>(width) * static_cast<std::size_t>(channels);
  const std::size_t rows = static_cast<std::size_t>(height);
  const std::size_t strip_rows = std::max<std::size_t>(1, kStripBytes / (row_bytes + 1));
  const std::size_t strip_count = (rows + strip_rows - 1) / strip_rows;
  std::vector<Strip> strips(strip_count);
  parallel_for_chunks(strip_count, 1, threads, [&](std::size_t begin, std::size_t end) {
    std::vector<std::uint8_t> filtered, trial;
    for (std::size_t s = begin; s < end; ++s) {
      const std::size_t y0 = s * strip_rows, y1 = std::min(rows, y0 + strip_rows);
      filtered.resize((y1 - y0) * (row_bytes + 1));
      for (std::size_t y = y0; y < y1; ++y)
        filter_row(samples + y * row_bytes, y > 0 ? samples + (y - 1) * row_bytes : nullptr, row_bytes, channels,
                   filtered.data() + (y - y0) * (row_bytes + 1), trial);
      deflate_strip(filtered, s + 1 == strip_count, level, strips[s]);
    }
  });

  // The zlib stream: header (deflate, 32K window, default level; 0x789c is divisible by 31 as
  // the format requires), the strips, and the Adler-32 of all the filtered bytes.
  std::vector<std::uint8_t> stream{0x78, 0x9c};
  uLong adler = adler32(0, nullptr, 0);
  for (const Strip& strip : strips) {
    stream.insert(stream.end(), strip.deflated.begin(), strip.deflated.end());
    adler = adler32_combine(adler, strip.adler, static_cast<z_off_t>(strip.length));
  }
  put32(stream, static_cast<std::uint32_t>(adler));

  static constexpr std::uint8_t kColourTypes[] = {0, 4, 2, 6};  // grey, grey+alpha, RGB, RGBA
  std::vector<std::uint8_t> out{0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  out.reserve(stream.size() + stream.size() / kChunkBytes * 12 + 64);
  std::vector<std::uint8_t> header;
  put32(header, static_cast<std::uint32_t>(width));
  put32(header, static_cast<std::uint32_t>(height));
  header.insert(header.end(), {8, kColourTypes[channels - 1], 0, 0, 0});  // depth 8, no interlace
  put_chunk(out, "IHDR", header.data(), header.size());
  for (std::size_t at = 0; at < stream.size(); at += kChunkBytes)
    put_chunk(out, "IDAT", stream.data() + at, std::min(kChunkBytes, stream.size() - at));
  put_chunk(out, "IEND", nullptr, 0);
  return out;
}

}  // namespace proctex::image::detail
