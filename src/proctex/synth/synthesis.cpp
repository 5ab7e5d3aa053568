#include "proctex/synth/synthesis.h"

#include <algorithm>
#include <sstream>
#include <string>

#include "proctex/base/error.h"
#include "proctex/synth/coherence.h"
#include "proctex/synth/wei_levoy.h"

namespace proctex::synth {
namespace {

std::string shortest(float v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

void check_options(const image::Image& exemplar, const SynthOptions& o) {
  if (exemplar.width < kMinExemplarSide || exemplar.height < kMinExemplarSide)
    throw UserError("the exemplar is " + std::to_string(exemplar.width) + "x" + std::to_string(exemplar.height) +
                    "; it must be at least " + std::to_string(kMinExemplarSide) + "x" +
                    std::to_string(kMinExemplarSide) + " pixels");
  if (exemplar.width > kMaxExemplarSide || exemplar.height > kMaxExemplarSide)
    throw UserError("the exemplar is " + std::to_string(exemplar.width) + "x" + std::to_string(exemplar.height) +
                    "; at most " + std::to_string(kMaxExemplarSide) + " pixels a side are taken");
  if (o.width < 1 || o.height < 1 || o.width > kMaxOutputSide || o.height > kMaxOutputSide)
    throw UserError("--size " + std::to_string(o.width) + "x" + std::to_string(o.height) + ": give 1 to " +
                    std::to_string(kMaxOutputSide) + " pixels a side");
  if (o.levels < 0 || o.levels > 16)
    throw UserError("--levels " + std::to_string(o.levels) + ": give 1 to 16 (0: chosen from the exemplar)");
  if (o.neighbourhood != 0 && (o.neighbourhood < 3 || o.neighbourhood > 21 || o.neighbourhood % 2 == 0))
    throw UserError("--neighbourhood " + std::to_string(o.neighbourhood) + ": give an odd size from 3 to 21");
  if (!(o.jitter >= 0.0f && o.jitter <= 1.0f))
    throw UserError("--jitter " + shortest(o.jitter) + ": give 0 to 1");
  if (o.passes < 1 || o.passes > 16) throw UserError("--passes " + std::to_string(o.passes) + ": give 1 to 16");
  if (o.similar < 0 || o.similar > 8) throw UserError("--similar " + std::to_string(o.similar) + ": give 0 to 8");
  if (o.threads < 0) throw UserError("--threads " + std::to_string(o.threads) + ": must be 0 (all) or more");
}

// Down to an exemplar level 16 to 31 pixels across: coarser, a structure such as parquet's
// squares blurs away and cannot be arranged any more.
int default_levels(const image::Image& exemplar) {
  int side = std::min(exemplar.width, exemplar.height), levels = 1;
  while (side >= 32) {
    side = (side + 1) / 2;
    ++levels;
  }
  return levels;
}

}  // namespace

SynthResult synthesize(const image::Image& exemplar, const SynthOptions& options) {
  check_options(exemplar, options);
  const int levels = options.levels > 0 ? options.levels : default_levels(exemplar);
  SynthResult result;
  switch (options.method) {
    case Method::coherence: result.coords = synthesize_coherence(exemplar, options, levels); break;
    case Method::wei_levoy: result.coords = synthesize_wei_levoy(exemplar, options, levels); break;
  }
  result.image = apply_coords(result.coords, exemplar);
  return result;
}

std::optional<Method> parse_method(std::string_view name) {
  if (name == "coherence") return Method::coherence;
  if (name == "wei-levoy") return Method::wei_levoy;
  return std::nullopt;
}

std::optional<Search> parse_search(std::string_view name) {
  if (name == "tree") return Search::tree;
  if (name == "exhaustive") return Search::exhaustive;
  return std::nullopt;
}

}  // namespace proctex::synth
