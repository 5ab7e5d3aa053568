// `proctex spectrum IMAGE -o OUT [--json]`: the power spectrum of an image as a figure (log
// spectrum beside its radial profile), optionally with its peak frequency and bandwidth as JSON.
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "cli/commands.h"
#include "proctex/image/color.h"
#include "proctex/image/image_io.h"
#include "proctex/image/spectrum.h"

namespace proctex::cli {

namespace {

struct SpectrumArgs {
  std::string input;
  std::string output;
  bool json = false;
  bool no_window = false;
};

void run_spectrum(const SpectrumArgs& args) {
  const image::Image source = image::read_image(args.input);
  // Colour images are analysed by luminance, so the figure shows what the eye sees as detail.
  // A Hann window by default: otherwise the jump between opposite edges of an image that does
  // not tile paints a bright cross through the spectrum.
  const image::PowerSpectrum spectrum = image::power_spectrum(
      image::luminance(source), 0, args.no_window ? image::Window::None : image::Window::Hann);
  image::write_image(image::spectrum_figure(spectrum), args.output);
  if (args.json) {
    const image::SpectrumStats stats = image::spectrum_stats(spectrum);
    // ordered_json keeps the keys in the documented order.
    const nlohmann::ordered_json report = {{"peak_frequency", stats.peak_frequency},
                                           {"bandwidth", stats.bandwidth}};
    std::printf("%s\n", report.dump().c_str());
  }
}

}  // namespace

void add_spectrum_command(CLI::App& app) {
  auto args = std::make_shared<SpectrumArgs>();
  CLI::App* command = app.add_subcommand(
      "spectrum", "Plot an image's power spectrum and radial profile (channel 0, or luminance)");
  command->add_option("image", args->input, "Input image: .png, .jpg, .tif, .exr or .npy")
      ->required();
  command->add_option("-o,--output", args->output, "Figure to write: .png, .exr or .npy")
      ->required();
  command->add_flag("--json", args->json,
                    "Also print {\"peak_frequency\", \"bandwidth\"} in cycles per pixel");
  command->add_flag("--no-window", args->no_window,
                    "Transform the image as it is (for tiles), without the Hann window");
  command->callback([args] { run_spectrum(*args); });
}

}  // namespace proctex::cli
