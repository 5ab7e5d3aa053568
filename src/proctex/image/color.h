#pragma once
// Colour transforms on float images. Pixels are linear; no transfer curves are applied here.
#include "proctex/image/image.h"

namespace proctex::image {

// One-channel image: channel 0 of a 1- or 2-channel (grey, grey+alpha) image, or the Rec. 709
// luminance 0.2126 R + 0.7152 G + 0.0722 B of an image with three or more channels (alpha and
// further channels are ignored).
Image luminance(const Image& image);

}  // namespace proctex::image
