#pragma once
// `proctex bake TEX --show EXPR[@LINE]`: a value inside the texture baked as an image (docs/ptl.md,
// "Debugging"): scalars in false colour with their range printed, vectors as colours; EXR and
// NPY outputs keep the raw values.
#include <string>
#include <vector>

#include "proctex/texture/bake.h"

namespace proctex::cli {

struct ShowArgs {
  std::string texture_path, show, output;
  std::vector<std::string> settings;
  int width = 0, height = 0;
  float time = 0.0f;
  int frame = 0;
  std::string mouse;
};

// Bakes the shown value and writes it to args.output; prints what it is and its range.
void bake_show(const ShowArgs& args, const texture::BakeOptions& options);

}  // namespace proctex::cli
