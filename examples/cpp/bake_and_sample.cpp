// bake_and_sample TEXTURE.ptl OUT.png [NAME=VALUE ...]: compiles a PTL texture, bakes it to an
// image with the given uniform values, evaluates it at a few points, and samples fractal noise
// with its gradient on the same points: the three things a program embedding proctex does most.
#include <array>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "proctex/base/error.h"
#include "proctex/image/image_io.h"
#include "proctex/noise/noise.h"
#include "proctex/texture/bake.h"
#include "proctex/texture/parameters.h"
#include "proctex/texture/points.h"
#include "proctex/texture/texture.h"

namespace {

int run(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s TEXTURE.ptl OUT.png [NAME=VALUE ...]\n", argv[0]);
    return 2;
  }
  // Compile once; errors come back as diagnostics with file:line:col, not as exceptions.
  const proctex::texture::CompileResult compiled = proctex::texture::Texture::load(argv[1]);
  if (!compiled.texture) {
    std::fputs(compiled.formatted().c_str(), stderr);
    return 1;
  }
  const proctex::texture::Texture& texture = *compiled.texture;

  proctex::vm::ParameterValues parameters(texture.executable());
  proctex::texture::apply_settings(parameters, std::vector<std::string>(argv + 3, argv + argc));

  proctex::texture::BakeOptions bake;
  bake.width = bake.height = 256;
  bake.spp = 2;
  proctex::image::write_image(proctex::texture::bake(texture, parameters, bake), argv[2]);
  std::printf("baked %s to %s (%dx%d)\n", argv[1], argv[2], bake.width, bake.height);

  const std::vector<std::array<float, 3>> points = {
      {0.1f, 0.2f, 0.0f}, {0.5f, 0.5f, 0.0f}, {0.9f, 0.3f, 0.0f}, {0.25f, 0.75f, 0.0f}};
  const auto colours = proctex::texture::evaluate_points(texture, parameters, points);

  // Fractal gradient noise (fBm, 5 octaves) over the same points, batched, with its gradient.
  proctex::noise::NoiseSpec spec;
  spec.fractal.kind = proctex::noise::Fractal::Fbm;
  spec.fractal.octaves = 5.0f;
  const proctex::noise::Noise fbm(spec, 3);
  std::array<std::vector<float>, 3> coords;
  for (const auto& p : points)
    for (int a = 0; a < 3; ++a) coords[a].push_back(p[a] * 8.0f);
  const float* coord_arrays[3] = {coords[0].data(), coords[1].data(), coords[2].data()};
  std::vector<float> value(points.size());
  std::array<std::vector<float>, 3> gradient;
  for (auto& g : gradient) g.resize(points.size());
  float* gradient_arrays[3] = {gradient[0].data(), gradient[1].data(), gradient[2].data()};
  fbm.evaluate(points.size(), coord_arrays, value.data(), gradient_arrays);

  std::printf("point              texture RGBA                 fbm      d/dx     d/dy\n");
  for (std::size_t i = 0; i < points.size(); ++i)
    std::printf("(%.2f, %.2f)  %.4f %.4f %.4f %.4f  %8.5f %8.5f %8.5f\n", points[i][0], points[i][1],
                colours[i][0], colours[i][1], colours[i][2], colours[i][3], value[i], gradient[0][i],
                gradient[1][i]);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const proctex::UserError& e) {  // bad settings, unwritable output, run-time errors
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "internal error: %s\n", e.what());
    return 3;
  }
}
