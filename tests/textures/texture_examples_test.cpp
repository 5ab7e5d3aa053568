// The texture library (examples/textures): every gallery entry compiles without a warning,
// matches its golden image, gives the same bits on the batched and the scalar reference
// executor, and with one thread or two.
//
// Golden images are 64x64 PNGs in tests/textures/golden. After a deliberate change to a texture,
// look at the new pictures and regenerate them with PROCTEX_UPDATE_GOLDEN=1.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "proctex/image/image_io.h"
#include "proctex/texture/bake.h"
#include "proctex/texture/conventions.h"
#include "proctex/texture/parameters.h"
#include "proctex/texture/texture.h"

namespace proctex::texture {
namespace {

const std::filesystem::path kExamples = PROCTEX_EXAMPLES_DIR;
const std::filesystem::path kGolden = PROCTEX_GOLDEN_DIR;

struct GalleryEntry {
  std::string name, texture, caption;
  std::vector<std::string> settings;
  BakeOptions options;
};

std::string trim(const std::string& text) {
  const std::size_t begin = text.find_first_not_of(' ');
  if (begin == std::string::npos) return {};
  return text.substr(begin, text.find_last_not_of(' ') - begin + 1);
}

// The bake options of a gallery line; only the options the gallery uses.
void parse_options(const std::string& text, GalleryEntry& entry) {
  std::istringstream words(text);
  std::string word;
  while (words >> word) {
    if (word == "--set") {
      words >> word;
      entry.settings.push_back(word);
    } else if (word == "--spp") {
      words >> entry.options.spp;
    } else if (word == "--tileable") {
      entry.options.tileable = true;
    } else if (word == "--time") {
      words >> entry.options.time;
    } else {
      ADD_FAILURE() << entry.name << ": the test does not know option " << word;
    }
  }
}

std::vector<GalleryEntry> read_gallery() {
  std::vector<GalleryEntry> entries;
  std::ifstream file(kExamples / "gallery.txt");
  std::string line;
  while (std::getline(file, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> fields;
    std::size_t start = 0;
    for (;;) {
      const std::size_t bar = line.find('|', start);
      fields.push_back(trim(line.substr(start, bar == std::string::npos ? bar : bar - start)));
      if (bar == std::string::npos) break;
      start = bar + 1;
    }
    GalleryEntry entry;
    if (fields.size() != 4) {
      ADD_FAILURE() << "gallery.txt: bad line: " << line;
      continue;
    }
    entry.name = fields[0];
    entry.texture = fields[1];
    entry.caption = fields[2];
    parse_options(fields[3], entry);
    entries.push_back(entry);
  }
  return entries;
}

class TextureExample : public testing::TestWithParam<GalleryEntry> {
 protected:
  std::shared_ptr<const Texture> compile() {
    const CompileResult result = Texture::load((kExamples / GetParam().texture).string());
    EXPECT_TRUE(result.diagnostics.empty()) << result.formatted();
    return result.texture;
  }
};

image::Image bake_entry(const Texture& texture, const GalleryEntry& entry, int size, int threads,
                        bool reference) {
  vm::ParameterValues parameters(texture.executable());
  // As proctex bake: the tools' uniforms (u_resolution, iTime, ...) for this image, then --set.
  FrameInputs frame;
  frame.width = frame.height = size;
  frame.time = entry.options.time;
  bind_conventions(parameters, frame);
  apply_settings(parameters, entry.settings);
  BakeOptions options = entry.options;
  options.width = options.height = size;
  options.threads = threads;
  options.reference = reference;
  return bake(texture, parameters, options);
}

TEST_P(TextureExample, MatchesGoldenImage) {
  const auto texture = compile();
  ASSERT_TRUE(texture);
  const image::Image image = bake_entry(*texture, GetParam(), 64, 0, false);
  const std::filesystem::path golden = kGolden / (GetParam().name + ".png");
  if (std::getenv("PROCTEX_UPDATE_GOLDEN")) {
    image::write_image(image, golden);
    GTEST_SKIP() << "wrote " << golden;
  }
  ASSERT_TRUE(std::filesystem::exists(golden)) << golden << " is missing";
  const image::Image expected = image::read_image(golden);
  ASSERT_EQ(expected.width, image.width);
  ASSERT_EQ(expected.height, image.height);
  ASSERT_GE(expected.channels, 3);
  // The golden is 8-bit: a faithful bake is within half a step of it everywhere. Allow a few
  // pixels a little more (a colour right at a rounding boundary, libm differences).
  double total = 0.0, worst = 0.0;
  std::size_t off = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      for (int c = 0; c < 3; ++c) {
        const float want = expected.at(x, y, c);
        const float got = std::clamp(image.at(x, y, c), 0.0f, 1.0f);
        const double d = std::abs(static_cast<double>(want) - got);
        total += d;
        worst = std::max(worst, d);
        off += d > 1.01 / 255.0;
      }
  const double mean = total / (image.width * image.height * 3);
  EXPECT_LT(mean, 0.5 / 255.0) << GetParam().name;
  EXPECT_LE(off, 4u) << GetParam().name << ": pixels off by more than one step; worst " << worst;
}

TEST_P(TextureExample, BatchedEqualsReferenceAndThreadsChangeNoBit) {
  const auto texture = compile();
  ASSERT_TRUE(texture);
  const image::Image batched = bake_entry(*texture, GetParam(), 20, 1, false);
  const image::Image reference = bake_entry(*texture, GetParam(), 20, 1, true);
  const image::Image two_threads = bake_entry(*texture, GetParam(), 20, 2, false);
  ASSERT_EQ(batched.pixels.size(), reference.pixels.size());
  for (std::size_t i = 0; i < batched.pixels.size(); ++i) {
    ASSERT_EQ(std::bit_cast<std::uint32_t>(batched.pixels[i]),
              std::bit_cast<std::uint32_t>(reference.pixels[i]))
        << GetParam().name << " differs at value " << i << ": " << batched.pixels[i] << " vs "
        << reference.pixels[i];
    ASSERT_EQ(std::bit_cast<std::uint32_t>(batched.pixels[i]),
              std::bit_cast<std::uint32_t>(two_threads.pixels[i]));
  }
}

std::string entry_name(const testing::TestParamInfo<GalleryEntry>& entry) {
  return entry.param.name;
}

INSTANTIATE_TEST_SUITE_P(Gallery, TextureExample, testing::ValuesIn(read_gallery()), entry_name);

}  // namespace
}  // namespace proctex::texture
