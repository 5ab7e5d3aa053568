#include "proctex/image/color.h"

namespace proctex::image {

Image luminance(const Image& image) {
  Image grey(image.width, image.height, 1);
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      grey.at(x, y) = image.channels >= 3
                          ? 0.2126f * image.at(x, y, 0) + 0.7152f * image.at(x, y, 1) +
                                0.0722f * image.at(x, y, 2)
                          : image.at(x, y, 0);
    }
  }
  return grey;
}

}  // namespace proctex::image
