#pragma once
// `proctex bake TEX --show EXPR[@LINE]`: a value inside the texture baked as an image (docs/ptl.md,
// "Debugging"): scalars in false colour with their range printed, vectors as colours; EXR and
// NPY outputs keep the raw values.
#include <memory>
#include <string>
#include <vector>

#include "proctex/texture/bake.h"
#include "proctex/texture/texture.h"
#include "proctex/vm/parameter_values.h"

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

// For an atlas (`--show` with `--mesh`), which bakes colours only: the texture rewritten so that
// its colour is (x, y, z) of the shown value (part 0) or (w, components, 0) (part 1), compiled,
// with the frame and settings bound. bake_atlas_show joins the two bakes.
struct ShownTexture {
  std::shared_ptr<const texture::Texture> texture;
  vm::ParameterValues parameters;
};
ShownTexture show_colour_texture(const ShowArgs& args, int part);

// Writes the shown value from the two atlases' RGBA (show_colour_texture's parts 0 and 1), as
// bake_show writes it; texels outside the atlas's charts (alpha 0) are left out of the counts.
void bake_atlas_show(const ShowArgs& args, const image::Image& part0, const image::Image& part1);

}  // namespace proctex::cli
