#include "proctex/image/image_io.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <ctime>
#include <iterator>
#include <fstream>
#include <string>
#include <vector>

#include <png.h>

#include "proctex/base/error.h"
#include "proctex/image/detail/oiio_reader.h"
#include "proctex/image/detail/png_encode.h"

namespace proctex::image {
namespace {
namespace fs = std::filesystem;

class ImageIoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    static int counter = 0;
    dir_ = fs::temp_directory_path() / ("proctex_image_io_test_" + std::to_string(::getpid()) +
                                        "_" + std::to_string(counter++));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path path(const std::string& name) const { return dir_ / name; }
  std::size_t file_count() const {
    return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir_), {}));
  }
  void write_bytes(const fs::path& p, const std::string& bytes) const {
    std::ofstream(p, std::ios::binary)
        .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  }
  // Message of the UserError that fn throws, or "" when it throws none.
  template <typename Fn>
  static std::string error_of(Fn&& fn) {
    try {
      fn();
    } catch (const UserError& e) {
      return e.what();
    }
    return "";
  }

  fs::path dir_;
};

// Values on the 8-bit grid, so a PNG round trip is exact.
Image quantized_ramp(int w, int h, int c) {
  Image image(w, h, c);
  for (std::size_t i = 0; i < image.pixels.size(); ++i) {
    image.pixels[i] = static_cast<float>((i * 37) % 256) / 255.0f;
  }
  return image;
}

void expect_same(const Image& a, const Image& b, float tolerance) {
  ASSERT_EQ(a.width, b.width);
  ASSERT_EQ(a.height, b.height);
  ASSERT_EQ(a.channels, b.channels);
  for (std::size_t i = 0; i < a.pixels.size(); ++i) {
    ASSERT_NEAR(a.pixels[i], b.pixels[i], tolerance) << "at element " << i;
  }
}

TEST_F(ImageIoTest, PngRoundTripsOneToFourChannels) {
  for (int c = 1; c <= 4; ++c) {
    const Image image = quantized_ramp(7, 5, c);
    const fs::path p = path("ramp" + std::to_string(c) + ".png");
    write_image(image, p);
    expect_same(read_image(p), image, 1e-6f);
  }
}

// The parallel encoder (detail/png_encode.h) on an image of several strips, with rows that favour
// each of PNG's filters: libpng and OpenImageIO read back exactly what was written, and the file's
// bytes do not depend on the thread count.
TEST_F(ImageIoTest, PngInStripsReadsBackExactlyWhateverTheThreads) {
  for (int c = 1; c <= 4; ++c) {
    const int w = 300, h = 1100;
    std::vector<std::uint8_t> samples(static_cast<std::size_t>(w) * h * static_cast<std::size_t>(c));
    std::uint32_t state = 12345;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        for (int k = 0; k < c; ++k) {
          state = state * 1664525u + 1013904223u;
          const int kind = (y / 7) % 4;  // flat, horizontal ramp, vertical ramp, noise
          const int v = kind == 0 ? 90 : kind == 1 ? x + 3 * k : kind == 2 ? y + k : static_cast<int>(state >> 24);
          samples[(static_cast<std::size_t>(y) * w + static_cast<std::size_t>(x)) * static_cast<std::size_t>(c) +
                  static_cast<std::size_t>(k)] = static_cast<std::uint8_t>(v);
        }
    const std::vector<std::uint8_t> one = detail::encode_png(samples.data(), w, h, c, 1);
    const std::vector<std::uint8_t> two = detail::encode_png(samples.data(), w, h, c, 2);
    EXPECT_EQ(one, two) << c << " channels";
    const fs::path p = path("strips" + std::to_string(c) + ".png");
    write_bytes(p, std::string(one.begin(), one.end()));
    for (const Image& back : {read_image(p), detail::read_with_oiio(p)}) {
      ASSERT_EQ(back.width, w);
      ASSERT_EQ(back.height, h);
      ASSERT_EQ(back.channels, c);
      for (std::size_t i = 0; i < samples.size(); ++i)
        ASSERT_EQ(std::lround(back.pixels[i] * 255.0f), samples[i]) << c << " channels, sample " << i;
    }
  }
}

// The 8-bit quantiser rounds 255 v half away from zero exactly as std::lround does, also for the
// floats next to each half step (where adding 0.5 and truncating would round up wrongly).
TEST_F(ImageIoTest, PngQuantisesLikeLround) {
  Image image(256 * 5, 1, 1);
  for (int k = 0; k < 256; ++k) {
    const float half = (static_cast<float>(k) + 0.5f) / 255.0f;
    const float around[] = {std::nextafter(half, 0.0f), half, std::nextafter(half, 1.0f),
                            static_cast<float>(k) / 255.0f, std::nextafter(static_cast<float>(k) / 255.0f, 0.0f)};
    for (int j = 0; j < 5; ++j) image.pixels[static_cast<std::size_t>(5 * k + j)] = around[j];
  }
  write_image(image, path("halves.png"));
  const Image back = read_image(path("halves.png"));
  for (std::size_t i = 0; i < image.pixels.size(); ++i) {
    const long expected = std::lround(255.0f * std::clamp(image.pixels[i], 0.0f, 1.0f));
    ASSERT_EQ(std::lround(back.pixels[i] * 255.0f), expected) << "value " << image.pixels[i];
  }
}

TEST_F(ImageIoTest, PngStoresClampedValuesWithoutTransferCurve) {
  Image image(4, 1, 1);
  image.pixels = {0.5f, -1.0f, 2.0f, NAN};
  write_image(image, path("clamp.png"));
  const Image back = read_image(path("clamp.png"));
  EXPECT_NEAR(back.pixels[0], 128.0f / 255.0f, 1e-6f);  // linear 0.5, not sRGB-encoded 0.735
  EXPECT_EQ(back.pixels[1], 0.0f);
  EXPECT_EQ(back.pixels[2], 1.0f);
  EXPECT_EQ(back.pixels[3], 0.0f);
}

TEST_F(ImageIoTest, ExrRoundTripsFloatsExactly) {
  for (int c = 1; c <= 4; ++c) {
    Image image(6, 3, c);
    for (std::size_t i = 0; i < image.pixels.size(); ++i) {
      image.pixels[i] = static_cast<float>(i) * 0.37f - 3.0f;
    }
    const fs::path p = path("values" + std::to_string(c) + ".EXR");
    write_image(image, p);
    expect_same(read_image(p), image, 0.0f);
  }
}

// Every lossless compression gives back the same floats; the lossy pxr24 keeps 24 bits of them.
TEST_F(ImageIoTest, ExrCompressionsReadBack) {
  Image image(37, 21, 3);
  for (std::size_t i = 0; i < image.pixels.size(); ++i)
    image.pixels[i] = std::sin(static_cast<float>(i) * 0.37f) * 100.0f + static_cast<float>(i % 7);
  for (ExrCompression c : {ExrCompression::zip, ExrCompression::none, ExrCompression::rle, ExrCompression::zips,
                           ExrCompression::piz}) {
    WriteOptions options;
    options.exr_compression = c;
    write_image(image, path("c.exr"), options);
    expect_same(read_image(path("c.exr")), image, 0.0f);
  }
  WriteOptions lossy;
  lossy.exr_compression = ExrCompression::pxr24;
  write_image(image, path("lossy.exr"), lossy);
  const Image back = read_image(path("lossy.exr"));
  for (std::size_t i = 0; i < image.pixels.size(); ++i)
    ASSERT_NEAR(back.pixels[i], image.pixels[i], 1e-4f * (1.0f + std::fabs(image.pixels[i])));
  EXPECT_EQ(parse_exr_compression("piz"), ExrCompression::piz);
  EXPECT_EQ(error_of([] { parse_exr_compression("zstd", "--compression"); }),
            "--compression zstd: give zip|none|rle|zips|piz|pxr24|dwaa|dwab");
}

TEST_F(ImageIoTest, ExrBytesCarryNoTimestamp) {
  // The same image must give the same file at any time: no capture date from the clock.
  const Image image = quantized_ramp(5, 4, 3);
  write_image(image, path("a.exr"));
  std::ifstream in(path("a.exr"), std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  char today[16];
  const std::time_t now = std::time(nullptr);
  std::strftime(today, sizeof today, "%Y:%m:%d", std::localtime(&now));
  EXPECT_EQ(bytes.find(today), std::string::npos) << "the EXR holds today's date";
  write_image(image, path("b.exr"));
  std::ifstream again(path("b.exr"), std::ios::binary);
  EXPECT_EQ(bytes, std::string((std::istreambuf_iterator<char>(again)), std::istreambuf_iterator<char>()));
}

TEST_F(ImageIoTest, ExrKeepsChannelOrderBeyondFour) {
  // EXR lists channels alphabetically (A before R, channel10 before channel4): reading must
  // restore the written order for any count.
  for (int c : {2, 5, 11}) {
    Image image(3, 2, c);
    for (std::size_t i = 0; i < image.pixels.size(); ++i) image.pixels[i] = static_cast<float>(i);
    const fs::path p = path("order" + std::to_string(c) + ".exr");
    write_image(image, p);
    expect_same(read_image(p), image, 0.0f);
  }
}

// A PNG written by libpng itself, in a format proctex does not write (so reading is tested on
// what other programs make): `rows` holds the packed samples, most significant byte first.
void write_png_with(const fs::path& p, int width, int height, int depth, int color_type,
                    const std::vector<std::uint8_t>& rows,
                    const std::vector<png_color>& palette = {},
                    const std::vector<std::uint8_t>& alpha = {}) {
  std::FILE* file = std::fopen(p.c_str(), "wb");
  ASSERT_NE(file, nullptr);
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  png_init_io(png, file);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), depth,
               color_type, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  if (!palette.empty()) png_set_PLTE(png, info, palette.data(), static_cast<int>(palette.size()));
  if (!alpha.empty()) png_set_tRNS(png, info, alpha.data(), static_cast<int>(alpha.size()), nullptr);
  png_write_info(png, info);
  const std::size_t row_bytes = rows.size() / static_cast<std::size_t>(height);
  for (int y = 0; y < height; ++y)
    png_write_row(png, rows.data() + static_cast<std::size_t>(y) * row_bytes);
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  std::fclose(file);
}

TEST_F(ImageIoTest, Png16BitPaletteAndLowBitDepthFilesAreRead) {
  write_png_with(path("grey16.png"), 3, 1, 16, PNG_COLOR_TYPE_GRAY, {0x00, 0x00, 0xff, 0xff, 0x80, 0x00});
  const Image grey = read_image(path("grey16.png"));
  ASSERT_EQ(grey.width, 3);
  ASSERT_EQ(grey.channels, 1);
  EXPECT_EQ(grey.pixels[0], 0.0f);
  EXPECT_EQ(grey.pixels[1], 1.0f);
  EXPECT_NEAR(grey.pixels[2], 32768.0f / 65535.0f, 1e-7f);

  // Palette with transparency: red, then half-transparent blue; becomes RGBA.
  write_png_with(path("palette.png"), 2, 1, 8, PNG_COLOR_TYPE_PALETTE, {0, 1},
                 {{255, 0, 0}, {0, 0, 255}}, {255, 128});
  const Image indexed = read_image(path("palette.png"));
  ASSERT_EQ(indexed.channels, 4);
  const float expected[] = {1, 0, 0, 1, 0, 0, 1, 128.0f / 255.0f};
  for (int i = 0; i < 8; ++i) EXPECT_NEAR(indexed.pixels[static_cast<std::size_t>(i)], expected[i], 1e-6f) << i;

  // 1-bit grey, 8 pixels in one byte: 1 0 1 1 0 0 0 1.
  write_png_with(path("bits.png"), 8, 1, 1, PNG_COLOR_TYPE_GRAY, {0xb1});
  const Image bits = read_image(path("bits.png"));
  ASSERT_EQ(bits.width, 8);
  const float on[] = {1, 0, 1, 1, 0, 0, 0, 1};
  for (int i = 0; i < 8; ++i) EXPECT_EQ(bits.pixels[static_cast<std::size_t>(i)], on[i]) << i;
}

TEST_F(ImageIoTest, TruncatedPngIsAnErrorNotACrash) {
  write_image(quantized_ramp(16, 16, 3), path("whole.png"));
  std::ifstream in(path("whole.png"), std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  write_bytes(path("cut.png"), bytes.substr(0, bytes.size() / 2));
  const std::string message = error_of([&] { read_image(path("cut.png")); });
  EXPECT_EQ(message, path("cut.png").string() + ": cannot read image: the file ends early (cut short?)");
}

TEST_F(ImageIoTest, NpyRoundTripsAndWritesNumpyHeader) {
  for (int c : {1, 3}) {
    Image image(4, 3, c);
    for (std::size_t i = 0; i < image.pixels.size(); ++i)
      image.pixels[i] = 0.1f * static_cast<float>(i);
    const fs::path p = path(std::to_string(c) + "channels.npy");
    write_image(image, p);
    expect_same(read_image(p), image, 0.0f);

    std::ifstream in(p, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), {});
    ASSERT_GE(bytes.size(), 10u);
    EXPECT_EQ(bytes.substr(0, 8), std::string("\x93NUMPY\x01\x00", 8));
    const std::size_t header_length = static_cast<unsigned char>(bytes[8]) |
                                      static_cast<std::size_t>(static_cast<unsigned char>(bytes[9]))
                                          << 8;
    EXPECT_EQ((10 + header_length) % 64, 0u);
    EXPECT_EQ(bytes.size(), 10 + header_length + image.pixels.size() * 4);
    const std::string header = bytes.substr(10, header_length);
    EXPECT_NE(header.find("'descr': '<f4'"), std::string::npos) << header;
    EXPECT_NE(header.find(c == 1 ? "'shape': (3, 4)" : "'shape': (3, 4, 3)"), std::string::npos)
        << header;
    EXPECT_EQ(header.back(), '\n');
  }
}

std::string npy_bytes(const std::string& header, const std::string& data, char major = 1) {
  std::string bytes("\x93NUMPY", 6);
  bytes += major;
  bytes += '\0';
  bytes += static_cast<char>(header.size() & 0xff);
  bytes += static_cast<char>(header.size() >> 8);
  if (major != 1) bytes += std::string(2, '\0');
  return bytes + header + data;
}

TEST_F(ImageIoTest, NpyReadsFloat64BigEndianAndVersion2) {
  const double values[2] = {0.25, -2.0};
  std::string data(reinterpret_cast<const char*>(values), sizeof values);
  write_bytes(path("f8.npy"),
              npy_bytes("{'descr': '<f8', 'fortran_order': False, 'shape': (1, 2), }\n", data, 2));
  Image image = read_image(path("f8.npy"));
  EXPECT_EQ(image.width, 2);
  EXPECT_EQ(image.height, 1);
  EXPECT_EQ(image.pixels, (std::vector<float>{0.25f, -2.0f}));

  const std::string big("\x3f\x80\x00\x00\xc0\x00\x00\x00", 8);  // 1.0f, -2.0f big-endian
  write_bytes(path("be.npy"),
              npy_bytes("{\"shape\":(2,1,1),\"fortran_order\":False,\"descr\":\">f4\"}", big));
  image = read_image(path("be.npy"));
  EXPECT_EQ(image.height, 2);
  EXPECT_EQ(image.channels, 1);
  EXPECT_EQ(image.pixels, (std::vector<float>{1.0f, -2.0f}));
}

TEST_F(ImageIoTest, MalformedNpyNamesFileAndProblem) {
  const std::string four_floats(16, '\0');
  const std::pair<std::string, std::string> cases[] = {
      {"NOTNUMPY........", "magic"},
      {npy_bytes("{'descr': '<i4', 'fortran_order': False, 'shape': (2, 2), }", four_floats),
       "'<i4'"},
      {npy_bytes("{'descr': '<f4', 'fortran_order': True, 'shape': (2, 2), }", four_floats),
       "Fortran"},
      {npy_bytes("{'descr': '<f4', 'fortran_order': False, 'shape': (4,), }", four_floats),
       "dimensions"},
      {npy_bytes("{'descr': '<f4', 'fortran_order': False, 'shape': (3, 2), }", four_floats),
       "truncated"},
      {npy_bytes("{'descr': '<f4', 'fortran_order': False, 'shape': (2, 2) ", four_floats),
       "header"},
      {npy_bytes("{'descr': '<f4', 'shape': (2, 2), }", four_floats), "fortran_order"},
  };
  for (const auto& [bytes, problem] : cases) {
    write_bytes(path("bad.npy"), bytes);
    const std::string message = error_of([&] { read_image(path("bad.npy")); });
    EXPECT_NE(message.find(path("bad.npy").string()), std::string::npos) << message;
    EXPECT_NE(message.find(problem), std::string::npos) << message;
  }
}

// A minimal uncompressed 16-bit greyscale TIFF, built by hand so the test needs no other writer.
std::string tiff16(const std::vector<std::uint16_t>& pixels, std::uint16_t w, std::uint16_t h) {
  std::string out("II*\0", 4);
  auto u16 = [&](std::uint32_t v) {
    out += static_cast<char>(v & 0xff);
    out += static_cast<char>(v >> 8 & 0xff);
  };
  auto u32 = [&](std::uint32_t v) {
    u16(v & 0xffff);
    u16(v >> 16);
  };
  const std::uint32_t data_offset = 8, data_bytes = static_cast<std::uint32_t>(pixels.size() * 2);
  u32(data_offset + data_bytes);  // IFD follows the pixel data
  for (const std::uint16_t p : pixels) u16(p);
  const std::uint32_t entries[][3] = {{256, 3, w}, {257, 3, h}, {258, 3, 16},
                                      {259, 3, 1}, {262, 3, 1}, {273, 4, data_offset},
                                      {277, 3, 1}, {278, 3, h}, {279, 4, data_bytes}};
  u16(static_cast<std::uint32_t>(std::size(entries)));
  for (const auto& e : entries) {
    u16(e[0]);
    u16(e[1]);
    u32(1);
    if (e[1] == 3) {
      u16(e[2]);
      u16(0);
    } else {
      u32(e[2]);
    }
  }
  u32(0);
  return out;
}

TEST_F(ImageIoTest, Tiff16BitIsScaledToUnitRange) {
  write_bytes(path("grey.tif"), tiff16({0, 65535, 32768}, 3, 1));
  const Image image = read_image(path("grey.tif"));
  ASSERT_EQ(image.width, 3);
  ASSERT_EQ(image.channels, 1);
  EXPECT_NEAR(image.pixels[0], 0.0f, 1e-6f);
  EXPECT_NEAR(image.pixels[1], 1.0f, 1e-6f);
  EXPECT_NEAR(image.pixels[2], 32768.0f / 65535.0f, 1e-5f);
}

TEST_F(ImageIoTest, WriteErrorsNamePathAndLeaveNoFile) {
  const Image image = quantized_ramp(2, 2, 1);
  const std::pair<fs::path, std::string> cases[] = {
      {path("out.bmp"), "unsupported extension '.bmp'"},
      {path("out"), "no extension"},
      {path("out.jpg"), "only .png, .exr and .npy"},
      {path("missing_dir") / "out.png", "does not exist"},
  };
  for (const auto& [target, problem] : cases) {
    const std::string message = error_of([&] { write_image(image, target); });
    EXPECT_NE(message.find(target.string()), std::string::npos) << message;
    EXPECT_NE(message.find(problem), std::string::npos) << message;
  }
  const std::string message =
      error_of([&] { write_image(quantized_ramp(2, 2, 5), path("five.png")); });
  EXPECT_NE(message.find("1 to 4 channels"), std::string::npos) << message;
  EXPECT_EQ(file_count(), 0u);
}

TEST_F(ImageIoTest, OverwritesExistingFile) {
  write_image(quantized_ramp(2, 2, 1), path("same.png"));
  write_image(quantized_ramp(3, 1, 3), path("same.png"));
  EXPECT_EQ(read_image(path("same.png")).width, 3);
  EXPECT_EQ(file_count(), 1u);
}

TEST_F(ImageIoTest, ReadErrorsNameFileAndProblem) {
  EXPECT_NE(error_of([&] {
              read_image(path("absent.png"));
            }).find(path("absent.png").string() + ": no such file"),
            std::string::npos);
  write_bytes(path("junk.png"), "this is not a PNG file");
  const std::string junk = error_of([&] { read_image(path("junk.png")); });
  EXPECT_NE(junk.find(path("junk.png").string() + ": cannot read image"), std::string::npos)
      << junk;
  EXPECT_EQ(junk.find('\n'), std::string::npos) << junk;
  write_bytes(path("notes.txt"), "text");
  EXPECT_NE(error_of([&] { read_image(path("notes.txt")); }).find("unsupported extension '.txt'"),
            std::string::npos);
  EXPECT_NE(error_of([&] { read_image(dir_); }).find("is a directory"), std::string::npos);
}

}  // namespace
}  // namespace proctex::image
