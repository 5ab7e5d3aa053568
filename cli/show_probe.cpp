#include "cli/show_probe.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>

#include "cli/frame_options.h"
#include "cli/texture_loading.h"
#include "proctex/base/error.h"
#include "proctex/image/image_io.h"
#include "proctex/texture/conventions.h"
#include "proctex/texture/parameters.h"
#include "proctex/texture/probe.h"

namespace proctex::cli {

namespace {

// Matplotlib's viridis colour map at five of its stops (van der Walt and Smith, CC0): dark blue
// for the smallest value through green to yellow for the largest, even in lightness.
constexpr std::array<std::array<float, 3>, 5> kViridis = {{{0.267f, 0.005f, 0.329f},
                                                           {0.229f, 0.322f, 0.546f},
                                                           {0.128f, 0.567f, 0.551f},
                                                           {0.369f, 0.789f, 0.383f},
                                                           {0.993f, 0.906f, 0.144f}}};

std::array<float, 3> false_colour(float t) {
  const float x = std::clamp(t, 0.0f, 1.0f) * 4.0f;
  const int i = std::min(3, static_cast<int>(x));
  const float f = x - static_cast<float>(i);
  std::array<float, 3> c;
  for (std::size_t k = 0; k < 3; ++k)
    c[k] = kViridis[static_cast<std::size_t>(i)][k] + f * (kViridis[static_cast<std::size_t>(i) + 1][k] - kViridis[static_cast<std::size_t>(i)][k]);
  return c;
}

std::string lower_extension(const std::string& path) {
  std::string ext = path.substr(std::min(path.size(), path.rfind('.') == std::string::npos ? path.size() : path.rfind('.')));
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

std::string read_source(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UserError(path + ": cannot read the texture");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The shown value's image (probe: 5 channels, the 4 components and their count), written and
// summed up; `outside` marks texels no chart covers (atlases), or is empty.
void write_shown(const ShowArgs& args, const texture::ProbeRequest& request, const image::Image& probe,
                 const std::vector<std::uint8_t>& outside);

ShownTexture bound(const ShowArgs& args, std::shared_ptr<const texture::Texture> texture) {
  vm::ParameterValues parameters(texture->executable());
  ShownTexture out{std::move(texture), std::move(parameters)};
  texture::bind_conventions(out.parameters, frame_inputs(args.width, args.height, args.time, args.frame, args.mouse));
  texture::apply_settings(out.parameters, args.settings);
  return out;
}

}  // namespace

void bake_show(const ShowArgs& args, const texture::BakeOptions& options) {
  const texture::ProbeRequest request = texture::parse_probe(args.show);
  const ShownTexture shown =
      bound(args, compile_texture(texture::probe_source(read_source(args.texture_path), request), args.texture_path));
  const std::vector<std::string> names(texture::kProbeOutputs.begin(), texture::kProbeOutputs.end());
  write_shown(args, request, texture::bake_outputs(*shown.texture, shown.parameters, options, names), {});
}

ShownTexture show_colour_texture(const ShowArgs& args, int part) {
  const texture::ProbeRequest request = texture::parse_probe(args.show);
  const std::string source = read_source(args.texture_path);
  const auto original = compile_texture(source, args.texture_path);
  std::string colour = "gl_FragColor";
  int components = 4;
  for (const ir::Output& o : original->program().outputs)
    if (o.role == ir::OutputRole::Color) colour = o.name, components = static_cast<int>(o.regs.size());
  const std::string rgb = part == 0 ? "ptl_probe_value.xyz" : "vec3(ptl_probe_value.w, ptl_probe_count, 0.0)";
  return bound(args, compile_texture(texture::probe_rgb_source(source, request, colour, components, rgb), args.texture_path));
}

void bake_atlas_show(const ShowArgs& args, const image::Image& part0, const image::Image& part1) {
  image::Image probe(part0.width, part0.height, 5);
  std::vector<std::uint8_t> outside(part0.pixel_count());
  for (std::size_t i = 0; i < part0.pixel_count(); ++i) {
    for (std::size_t c = 0; c < 3; ++c) probe.pixels[i * 5 + c] = part0.pixels[i * 4 + c];
    probe.pixels[i * 5 + 3] = part1.pixels[i * 4];
    probe.pixels[i * 5 + 4] = part1.pixels[i * 4 + 1];
    outside[i] = part0.pixels[i * 4 + 3] <= 0.0f;
  }
  write_shown(args, texture::parse_probe(args.show), probe, outside);
}

namespace {

void write_shown(const ShowArgs& args, const texture::ProbeRequest& request, const image::Image& probe,
                 const std::vector<std::uint8_t>& outside) {
  // How many components the value has (the same wherever it was reached), and each one's range.
  const std::size_t pixels = probe.pixel_count();
  int components = 0;
  std::size_t unreached = 0, off_charts = 0;
  std::array<float, 4> lo, hi;
  lo.fill(std::numeric_limits<float>::infinity());
  hi.fill(-std::numeric_limits<float>::infinity());
  for (std::size_t i = 0; i < pixels; ++i) {
    const float n = probe.pixels[i * 5 + 4];
    if (!outside.empty() && outside[i]) {
      ++off_charts;
      continue;
    }
    if (!(n > 0.5f)) {
      ++unreached;
      continue;
    }
    components = std::max(components, static_cast<int>(std::lround(n)));
    for (std::size_t c = 0; c < 4; ++c) {
      lo[c] = std::min(lo[c], probe.pixels[i * 5 + c]);
      hi[c] = std::max(hi[c], probe.pixels[i * 5 + c]);
    }
  }
  const std::string where = request.line ? "at the end of line " + std::to_string(*request.line) : "when main returns";
  if (components == 0)
    throw UserError("--show " + args.show + ": no pixel reached the capture " + where + " (a return or discard before it?)");

  const bool raw = lower_extension(args.output) != ".png";
  image::Image out(probe.width, probe.height, raw ? components : 4);
  for (std::size_t i = 0; i < pixels; ++i) {
    const float* p = &probe.pixels[i * 5];
    const bool reached = p[4] > 0.5f && (outside.empty() || !outside[i]);
    float* q = &out.pixels[i * static_cast<std::size_t>(out.channels)];
    if (raw) {
      for (int c = 0; c < components; ++c) q[c] = p[c];
      continue;
    }
    if (components == 1) {
      const float span = hi[0] - lo[0];
      const auto c = false_colour(span > 0.0f ? (p[0] - lo[0]) / span : 0.5f);
      q[0] = c[0], q[1] = c[1], q[2] = c[2];
    } else {
      for (int c = 0; c < 3; ++c) q[c] = c < components ? p[c] : 0.0f;
    }
    q[3] = reached ? 1.0f : 0.0f;  // transparent where the capture was not reached
  }
  image::write_image(out, args.output);

  static const char* kTypes[] = {"", "float", "vec2", "vec3", "vec4"};
  std::printf("%s: %s %s", request.expression.c_str(), kTypes[components], where.c_str());
  static const char kAxes[] = "xyzw";
  for (int c = 0; c < components; ++c) {
    if (components == 1) std::printf(", range [%g, %g]", lo[0], hi[0]);
    else std::printf(", %c in [%g, %g]", kAxes[c], lo[static_cast<std::size_t>(c)], hi[static_cast<std::size_t>(c)]);
  }
  if (!raw) std::printf(components == 1 ? "; false colour: low dark blue, high yellow" : "; shown as RGB");
  if (unreached) std::printf("; %zu of %zu pixels did not reach it (transparent)", unreached, pixels - off_charts);
  if (off_charts) std::printf("; %zu texels outside the charts (transparent)", off_charts);
  std::printf("\n");
}

}  // namespace

}  // namespace proctex::cli
