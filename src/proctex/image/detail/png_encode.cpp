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

// Paeth's predictor without branches, so that the filter loops vectorise.
inline std::uint8_t paeth(int a, int b, int c) {
  const int p = a + b - c;
  const int pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  const int bc = pb <= pc ? b : c;
  return static_cast<std::uint8_t>(pa <= pb && pa <= pc ? a : bc);
}

// The byte filter `type` (PNG's 0..4) gives for x with neighbours a (left), b (up), c (up left).
inline std::uint8_t filtered(int type, int x, int a, int b, int c) {
  switch (type) {
    case 0: return static_cast<std::uint8_t>(x);
    case 1: return static_cast<std::uint8_t>(x - a);
    case 2: return static_cast<std::uint8_t>(x - b);
    case 3: return static_cast<std::uint8_t>(x - ((a + b) >> 1));
    default: return static_cast<std::uint8_t>(x - paeth(a, b, c));
  }
}

inline int magnitude(std::uint8_t v) { return std::abs(static_cast<int>(static_cast<std::int8_t>(v))); }

// Filters one row (PNG's five filter types, chosen by libpng's heuristic: the least sum of the
// output bytes read as signed) into out[0] (the filter type) and out[1 .. row_bytes]. The sums
// come from one pass over the row, then only the chosen filter is written. The first row's
// `previous` is a row of zeros.
void filter_row(const std::uint8_t* row, const std::uint8_t* previous, std::size_t row_bytes, int bpp,
                std::uint8_t* out) {
  const std::size_t step = static_cast<std::size_t>(bpp);
  std::uint64_t sums[5] = {0, 0, 0, 0, 0};
  // The first pixel has no left neighbour (a = c = 0).
  for (std::size_t i = 0; i < step && i < row_bytes; ++i)
    for (int t = 0; t < 5; ++t) sums[t] += static_cast<std::uint64_t>(magnitude(filtered(t, row[i], 0, previous[i], 0)));
  // 32-bit sums (they vectorise) over blocks short enough not to overflow: 2^23 bytes of 128.
  for (std::size_t block = step; block < row_bytes; block += std::size_t{1} << 23) {
    const std::size_t block_end = std::min(row_bytes, block + (std::size_t{1} << 23));
    std::uint32_t s0 = 0, s1 = 0, s2 = 0, s3 = 0, s4 = 0;
    for (std::size_t i = block; i < block_end; ++i) {
      const int x = row[i], a = row[i - step], b = previous[i], c = previous[i - step];
      s0 += static_cast<std::uint32_t>(magnitude(static_cast<std::uint8_t>(x)));
      s1 += static_cast<std::uint32_t>(magnitude(static_cast<std::uint8_t>(x - a)));
      s2 += static_cast<std::uint32_t>(magnitude(static_cast<std::uint8_t>(x - b)));
      s3 += static_cast<std::uint32_t>(magnitude(static_cast<std::uint8_t>(x - ((a + b) >> 1))));
      s4 += static_cast<std::uint32_t>(magnitude(static_cast<std::uint8_t>(x - paeth(a, b, c))));
    }
    sums[0] += s0, sums[1] += s1, sums[2] += s2, sums[3] += s3, sums[4] += s4;
  }
  int best = 0;
  for (int t = 1; t < 5; ++t)
    if (sums[t] < sums[best]) best = t;
  out[0] = static_cast<std::uint8_t>(best);
  std::uint8_t* bytes = out + 1;
  for (std::size_t i = 0; i < step && i < row_bytes; ++i) bytes[i] = filtered(best, row[i], 0, previous[i], 0);
  switch (best) {  // one loop per type, each vectorised
    case 0: std::memcpy(bytes, row, row_bytes); break;
    case 1: for (std::size_t i = step; i < row_bytes; ++i) bytes[i] = static_cast<std::uint8_t>(row[i] - row[i - step]); break;
    case 2: for (std::size_t i = step; i < row_bytes; ++i) bytes[i] = static_cast<std::uint8_t>(row[i] - previous[i]); break;
    case 3:
      for (std::size_t i = step; i < row_bytes; ++i)
        bytes[i] = static_cast<std::uint8_t>(row[i] - ((row[i - step] + previous[i]) >> 1));
      break;
    default:
      for (std::size_t i = step; i < row_bytes; ++i)
        bytes[i] = static_cast<std::uint8_t>(row[i] - paeth(row[i - step], previous[i], previous[i - step]));
      break;
  }
}

struct Strip {
  std::vector<std::uint8_t> deflated;
  uLong adler = 0;
  std::size_t length = 0;  // filtered bytes
};

// Deflates one strip through `scratch` (kept by the worker, so that its pages are touched once),
// keeping only the bytes made.
void deflate_strip(const std::vector<std::uint8_t>& filtered, bool last, int level, std::vector<std::uint8_t>& scratch,
                   Strip& strip) {
  z_stream z{};
  if (deflateInit2(&z, level, Z_DEFLATED, -15, 8, Z_DEFAULT_STRATEGY) != Z_OK)
    throw std::runtime_error("zlib: deflateInit2 failed");
  const std::size_t bound = deflateBound(&z, static_cast<uLong>(filtered.size())) + 64;
  if (scratch.size() < bound) scratch.resize(bound);
  z.next_in = const_cast<Bytef*>(filtered.data());
  z.avail_in = static_cast<uInt>(filtered.size());
  z.next_out = scratch.data();
  z.avail_out = static_cast<uInt>(bound);
  const int result = deflate(&z, last ? Z_FINISH : Z_FULL_FLUSH);
  const bool ok = last ? result == Z_STREAM_END : (result == Z_OK && z.avail_in == 0);
  strip.deflated.assign(scratch.data(), scratch.data() + (bound - z.avail_out));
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
    std::vector<std::uint8_t> filtered, scratch;
    const std::vector<std::uint8_t> zeros(row_bytes, 0);
    for (std::size_t s = begin; s < end; ++s) {
      const std::size_t y0 = s * strip_rows, y1 = std::min(rows, y0 + strip_rows);
      filtered.resize((y1 - y0) * (row_bytes + 1));
      for (std::size_t y = y0; y < y1; ++y)
        filter_row(samples + y * row_bytes, y > 0 ? samples + (y - 1) * row_bytes : zeros.data(), row_bytes, channels,
                   filtered.data() + (y - y0) * (row_bytes + 1));
      deflate_strip(filtered, s + 1 == strip_count, level, scratch, strips[s]);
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
