// `proctex maketx IMAGE -o TILED.exr [--tile N]`: an image as a tiled, mipmapped texture, for
// image textures larger than memory comfortably holds: look-ups then read only the tiles they
// touch (texture/tiled_texture.h). Prints the texture's size, levels and tiles.
#include <cstdio>
#include <memory>
#include <string>

#include "cli/commands.h"
#include "proctex/base/error.h"
#include "proctex/image/tiled_exr.h"
#include "proctex/texture/tiled_texture.h"

namespace proctex::cli {

namespace {

struct MaketxArgs {
  std::string input;
  std::string output;
  int tile = 64;
};

void run_maketx(const MaketxArgs& args) {
  const std::filesystem::path out(args.output);
  if (out.extension() != ".exr") throw UserError(args.output + ": a tiled texture is an .exr file");
  texture::write_tiled_texture(args.input, out, args.tile);
  const image::TiledExrReader written(out);
  const image::TiledLayout& layout = written.layout();
  std::printf("%s: %dx%d, %d levels, %dx%d tiles\n", args.output.c_str(), layout.width, layout.height, layout.levels,
              layout.tile_width, layout.tile_height);
}

}  // namespace

void add_maketx_command(CLI::App& app) {
  auto args = std::make_shared<MaketxArgs>();
  CLI::App* command = app.add_subcommand(
      "maketx", "Make an image a tiled, mipmapped texture (EXR), read a tile at a time by image textures");
  command->add_option("image", args->input, "Input image: .png or .exr of any size (read by bands), .jpg, .tif or .npy")
      ->required();
  command->add_option("-o,--output", args->output, "Tiled texture to write (.exr)")->required();
  command->add_option("--tile", args->tile, "Tile side in texels (8 to 1024; default 64)");
  command->callback([args] { run_maketx(*args); });
}

}  // namespace proctex::cli
