// libFuzzer target for the image readers (`--init`, `--diffusion-map`, exemplars, textures):
// the first byte picks the format (PNG, EXR, JPEG, TIFF, .npy), the rest is written to a file in
// /dev/shm and read with image::read_image. Any bytes must give a consistent image or a
// UserError naming the file. Run with scripts/fuzz image.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

#include "proctex/base/error.h"
#include "proctex/image/image_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const char* kExtensions[] = {".png", ".exr", ".jpg", ".tif", ".npy"};
  if (size < 1) return 0;
  const std::string path = "/dev/shm/proctex_image_fuzz_" + std::to_string(getpid()) + kExtensions[data[0] % 5];
  if (std::FILE* f = std::fopen(path.c_str(), "wb")) {
    std::fwrite(data + 1, 1, size - 1, f);
    std::fclose(f);
  } else {
    return 0;
  }
  try {
    const proctex::image::Image image = proctex::image::read_image(path);
    if (image.width <= 0 || image.height <= 0 || image.channels <= 0) __builtin_trap();
    if (image.pixels.size() != image.pixel_count() * static_cast<std::size_t>(image.channels)) __builtin_trap();
  } catch (const proctex::UserError& e) {
    if (std::string_view(e.what()).find(path) == std::string_view::npos) __builtin_trap();  // names the file
  }
  std::remove(path.c_str());
  return 0;
}
