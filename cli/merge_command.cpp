// `proctex merge PART.exr ... -o OUT.png|exr`: the parts of one image that tasks wrote (`render`
// or `bake` with --tile I/N, or any EXR whose data window is part of its display window) joined
// into the whole, the same bytes as the image made in one run (docs/cluster.md). Every pixel
// must come from exactly one part; a part of another image, a missing part or an overlap is an
// error naming the part or the rows.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "cli/commands.h"
#include "proctex/base/error.h"
#include "proctex/image/image_io.h"
#include "proctex/render/film.h"

namespace proctex::cli {

namespace {

struct MergeArgs {
  std::vector<std::string> parts;
  std::string output;
};

std::string size_text(int w, int h) { return std::to_string(w) + "x" + std::to_string(h); }

// The first run of rows [a, b] with a pixel `covered` says is not (once) covered, as text.
std::string uncovered_rows(const std::vector<std::uint8_t>& covered, int width, int height) {
  int first = -1, last = -1;
  for (int y = 0; y < height; ++y) {
    bool full = true;
    for (int x = 0; x < width && full; ++x) full = covered[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)] != 0;
    if (!full && first < 0) first = y;
    if (!full) last = y;
    else if (first >= 0) break;
  }
  if (first < 0) return "";
  return first == last ? "row " + std::to_string(first) : "rows " + std::to_string(first) + "-" + std::to_string(last);
}

void run_merge(const MergeArgs& a) {
  const std::filesystem::path out(a.output);
  image::check_writable_format(out);
  std::vector<image::ReadPart> parts;
  std::vector<std::pair<int, int>> sizes;  // each part's width and height
  image::Image whole;
  std::vector<std::uint8_t> covered;
  for (const std::string& path : a.parts) {
    image::ReadPart part = image::read_image_part(path);
    const image::ImagePart& at = part.part;
    if (parts.empty()) {
      whole = image::Image(at.full_width, at.full_height, part.image.channels);
      covered.assign(static_cast<std::size_t>(at.full_width) * static_cast<std::size_t>(at.full_height), 0);
    } else {
      const image::ReadPart& first = parts.front();
      if (at.full_width != whole.width || at.full_height != whole.height)
        throw UserError(path + ": a part of a " + size_text(at.full_width, at.full_height) + " image, but " + a.parts.front() +
                        " is a part of a " + size_text(whole.width, whole.height) + " one");
      if (part.image.channels != whole.channels)
        throw UserError(path + ": has " + std::to_string(part.image.channels) + " channels, but " + a.parts.front() + " has " +
                        std::to_string(whole.channels));
      if (at.display != first.part.display)
        throw UserError(path + ": made for another picture ('" + at.display + "') than " + a.parts.front() + " ('" +
                        first.part.display + "')");
    }
    // Row by row: a run of the part's pixels, none of them covered yet.
    const std::size_t channels = static_cast<std::size_t>(whole.channels), w = static_cast<std::size_t>(part.image.width);
    for (int y = 0; y < part.image.height; ++y) {
      const std::size_t to = static_cast<std::size_t>(at.y + y) * static_cast<std::size_t>(whole.width) + static_cast<std::size_t>(at.x);
      const auto taken = std::find(covered.begin() + static_cast<std::ptrdiff_t>(to), covered.begin() + static_cast<std::ptrdiff_t>(to + w),
                                   std::uint8_t{1});
      if (taken != covered.begin() + static_cast<std::ptrdiff_t>(to + w)) {
        const int x = at.x + static_cast<int>(taken - (covered.begin() + static_cast<std::ptrdiff_t>(to)));
        std::string other;
        for (std::size_t k = 0; k < parts.size(); ++k) {
          const image::ImagePart& p = parts[k].part;
          if (x >= p.x && x < p.x + sizes[k].first && at.y + y >= p.y && at.y + y < p.y + sizes[k].second) other = a.parts[k];
        }
        throw UserError(path + ": overlaps " + other + " (at pixel " + std::to_string(x) + ", " + std::to_string(at.y + y) +
                        "); each pixel must come from one part");
      }
      std::fill_n(covered.begin() + static_cast<std::ptrdiff_t>(to), w, std::uint8_t{1});
      std::copy_n(&part.image.pixels[static_cast<std::size_t>(y) * w * channels], w * channels, &whole.pixels[to * channels]);
    }
    sizes.emplace_back(part.image.width, part.image.height);
    part.image = image::Image();  // the pixels are in the whole now
    parts.push_back(std::move(part));
  }
  if (const std::string missing = uncovered_rows(covered, whole.width, whole.height); !missing.empty())
    throw UserError(a.output + ": " + missing + " of the " + size_text(whole.width, whole.height) +
                    " image are in none of the " + std::to_string(parts.size()) + " parts (a task not run, or failed?)");
  const std::string& display = parts.front().part.display;
  const bool png = out.extension() == ".png" || out.extension() == ".PNG";
  if (png && !display.empty()) {
    const auto settings = render::display_settings(display);
    if (!settings) throw UserError(a.parts.front() + ": unknown picture note '" + display + "'");
    image::write_image(render::to_display(whole, *settings), out);
  } else {
    image::write_image(whole, out);
  }
  std::fprintf(stderr, "%s: %s from %zu parts\n", a.output.c_str(), size_text(whole.width, whole.height).c_str(), parts.size());
}

}  // namespace

void add_merge_command(CLI::App& app) {
  auto a = std::make_shared<MergeArgs>();
  CLI::App* cmd = app.add_subcommand(
      "merge", "join the parts of one image that tasks wrote (render/bake --tile I/N) into the whole: PNG or EXR");
  cmd->add_option("PARTS", a->parts, "the parts, EXR files whose data windows cover the display window once")
      ->required();
  cmd->add_option("-o,--output", a->output, "the whole image (.png, .exr or .npy)")->required();
  cmd->callback([a] { run_merge(*a); });
}

}  // namespace proctex::cli
