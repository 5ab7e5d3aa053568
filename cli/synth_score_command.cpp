// proctex synth-score EXEMPLAR OUTPUT [--neighbourhood N] [--coords FILE] [--tileable]
//                     [--threads T] [--json]
//
// The quality score of a synthesis result against its exemplar (synth/score.h; docs/synth.md,
// "Scoring"): one line per metric with what it measures, or one JSON object.
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "cli/commands.h"
#include "proctex/base/error.h"
#include "proctex/image/image_io.h"
#include "proctex/synth/coord_map.h"
#include "proctex/synth/score.h"

namespace proctex::cli {
namespace {

struct SynthScoreArgs {
  std::string exemplar, output, coords;
  int neighbourhood = 7;
  bool tileable = false;
  int threads = 0;
  bool json = false;
};

nlohmann::ordered_json score_json(const synth::Score& s, int neighbourhood) {
  nlohmann::ordered_json report = {{"coherence_mean", s.coherence_mean},
                                   {"coherence_p90", s.coherence_p90},
                                   {"coverage", s.coverage},
                                   {"histogram_distance", s.histogram_distance},
                                   {"seam_ratio", nullptr},
                                   {"islands", nullptr},
                                   {"exemplar_distance", s.exemplar_distance},
                                   {"samples", s.samples},
                                   {"neighbourhood", neighbourhood}};
  if (s.seam_ratio) report["seam_ratio"] = *s.seam_ratio;
  if (s.islands)
    report["islands"] = {{"largest_share", s.islands->largest_share},
                         {"mean_pixels", s.islands->mean_pixels},
                         {"count", s.islands->count}};
  return report;
}

void print_score(const synth::Score& s, int neighbourhood) {
  const int block = neighbourhood / 2 + 1;
  std::printf("coherence_mean      %8.4f  output neighbourhoods' distance to the nearest exemplar one, over the "
              "exemplar's to itself (1: as close, 0: copied)\n",
              s.coherence_mean);
  std::printf("coherence_p90       %8.4f  the same, 90th percentile\n", s.coherence_p90);
  std::printf("coverage            %8.4f  share of the exemplar's %dx%d blocks holding some sample's nearest match\n",
              s.coverage, block, block);
  std::printf("histogram_distance  %8.4f  total variation of the colour histograms, 8 bins a channel (0: same, "
              "1: disjoint)\n",
              s.histogram_distance);
  if (s.seam_ratio)
    std::printf("seam_ratio          %8.4f  distance across the output's wrap over the interior's (1: no seam)\n",
                *s.seam_ratio);
  if (s.islands)
    std::printf("islands             %8zu  regions copying the exemplar verbatim; the largest %.4f of the output, "
                "%.1f pixels on average\n",
                s.islands->count, s.islands->largest_share, s.islands->mean_pixels);
  std::printf("exemplar_distance   %8.4f  the normaliser: RMS distance of an exemplar neighbourhood to its nearest "
              "non-overlapping one\n",
              s.exemplar_distance);
  std::printf("samples             %8zu  output neighbourhoods (%dx%d) searched\n", s.samples, neighbourhood,
              neighbourhood);
}

void run_synth_score(const SynthScoreArgs& a) {
  if (a.neighbourhood < 3 || a.neighbourhood % 2 == 0)
    throw UserError("--neighbourhood " + std::to_string(a.neighbourhood) + ": give an odd size of 3 or more");
  if (a.threads < 0) throw UserError("--threads " + std::to_string(a.threads) + ": must be 0 (all) or more");
  const image::Image exemplar = image::read_image(a.exemplar);
  const image::Image output = image::read_image(a.output);
  std::optional<synth::CoordMap> coords;
  if (!a.coords.empty())
    coords = synth::coords_from_image(image::read_image(a.coords), exemplar.width, exemplar.height, a.coords);

  synth::ScoreOptions options;
  options.neighbourhood = a.neighbourhood;
  options.tileable = a.tileable;
  options.coords = coords ? &*coords : nullptr;
  options.threads = a.threads;
  synth::Score score;
  try {
    score = synth::score_synthesis(exemplar, output, options);
  } catch (const synth::ScoreInputError& e) {
    const std::string& path = e.input() == synth::ScoreInput::exemplar ? a.exemplar
                              : e.input() == synth::ScoreInput::output ? a.output
                                                                       : a.coords;
    throw UserError(path + ": " + e.detail());
  }
  if (a.json)
    std::printf("%s\n", score_json(score, a.neighbourhood).dump().c_str());
  else
    print_score(score, a.neighbourhood);
}

}  // namespace

void add_synth_score_command(CLI::App& app) {
  auto a = std::make_shared<SynthScoreArgs>();
  CLI::App* cmd = app.add_subcommand(
      "synth-score", "score a synthesised texture against its exemplar (coherence, coverage, colours, seam, copies)");
  cmd->add_option("EXEMPLAR", a->exemplar, "the exemplar image (.png, .jpg, .tif, .exr, .npy)")->required();
  cmd->add_option("OUTPUT", a->output, "the synthesised image, with the exemplar's channels")->required();
  cmd->add_option("--neighbourhood", a->neighbourhood, "N, odd: compare N x N neighbourhoods")
      ->capture_default_str();
  cmd->add_option("--coords", a->coords,
                  "the exemplar pixel of every output pixel (.exr or .npy, 2 channels x, y): adds the islands "
                  "copied verbatim");
  cmd->add_flag("--tileable", a->tileable, "the output wraps: add the seam ratio, join islands across the wrap");
  cmd->add_option("--threads", a->threads, "threads (0: all)")->capture_default_str();
  cmd->add_flag("--json", a->json, "print one JSON object instead of one line per metric");
  cmd->callback([a] { run_synth_score(*a); });
}

}  // namespace proctex::cli
