// The module loaded on demand (oiio_reader.h): reads an image with OpenImageIO.
#include <OpenImageIO/imageio.h>

#include <cstdio>
#include <exception>
#include <string>

#include "proctex/image/detail/read_limits.h"
#include "proctex/image/detail/oiio_reader.h"

namespace {

void set_error(char* error, std::size_t size, std::string message) {
  while (!message.empty() && (message.back() == '\n' || message.back() == ' ')) message.pop_back();
  for (char& c : message)
    if (c == '\n') c = ' ';
  std::snprintf(error, size, "%s", message.empty() ? "unknown OpenImageIO error" : message.c_str());
}

}  // namespace

extern "C" __attribute__((visibility("default"))) bool proctex_oiio_read(
    const char* path, proctex::image::Image* image, char* error, std::size_t error_size) {
  try {
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    auto in = OIIO::ImageInput::open(path, &config);
    if (!in) {
      set_error(error, error_size, OIIO::geterror());
      return false;
    }
    const OIIO::ImageSpec& spec = in->spec();
    if (spec.deep) {
      set_error(error, error_size, "deep images are not supported");
      return false;
    }
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0) {
      set_error(error, error_size, "image is empty");
      return false;
    }
    if (!proctex::image::detail::readable_size(spec.width, spec.height, spec.nchannels)) {
      set_error(error, error_size, ("the image is " + std::to_string(spec.width) + "x" + std::to_string(spec.height) + " with " +
                                    std::to_string(spec.nchannels) + " channels, too large to read").c_str());
      return false;
    }
    *image = proctex::image::Image(spec.width, spec.height, spec.nchannels);
    // Asking for FLOAT makes OpenImageIO scale 8- and 16-bit integer data to [0, 1].
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, image->pixels.data())) {
      set_error(error, error_size, in->geterror());
      return false;
    }
    in->close();
    return true;
  } catch (const std::exception& e) {
    set_error(error, error_size, e.what());
    return false;
  }
}
