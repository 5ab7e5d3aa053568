#include "cli/frame_options.h"

#include <cmath>

#include "cli/noise_options.h"
#include "proctex/base/error.h"

namespace proctex::cli {

texture::FrameInputs frame_inputs(int width, int height, float time, int frame, const std::string& mouse) {
  if (!std::isfinite(time)) throw UserError("--time: expected a finite number of seconds");
  if (frame < 0) throw UserError("--frame " + std::to_string(frame) + ": must not be negative");
  texture::FrameInputs f;
  f.width = width;
  f.height = height;
  f.time = time;
  f.frame = frame;
  if (!mouse.empty()) {
    const std::vector<float> xy = parse_floats("--mouse", mouse, 2, 2);
    f.mouse = std::array<float, 2>{xy[0], xy[1]};
  }
  return f;
}

}  // namespace proctex::cli
