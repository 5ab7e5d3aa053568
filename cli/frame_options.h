#pragma once
// --time, --frame and --mouse X,Y: the frame for the uniforms shader tools bind by themselves
// (texture/conventions.h), for `proctex bake` and `proctex render`.
#include <string>

#include "proctex/texture/conventions.h"

namespace proctex::cli {

// UserError for a negative frame or a --mouse that is not two finite numbers.
texture::FrameInputs frame_inputs(int width, int height, float time, int frame, const std::string& mouse);

}  // namespace proctex::cli
