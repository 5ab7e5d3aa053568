#pragma once
// Wei and Levoy (2000), "Fast Texture Synthesis using Tree-structured Vector Quantization", as
// the reference method. Gaussian pyramids of the exemplar and of an output filled with noise (the
// exemplar's own pixels in random order, so its histogram); coarse to fine, each output pixel in
// scanline order takes the exemplar pixel whose neighbourhood best matches its own: the causal
// (L-shaped) square at its level, which holds only pixels already synthesised, and the full
// square around its parent one level coarser. The output is toroidal, so it always tiles.
// Sequential by nature, so the thread count cannot change the result.
#include "proctex/synth/synthesis.h"

namespace proctex::synth {

CoordMap synthesize_wei_levoy(const image::Image& exemplar, const SynthOptions& options, int levels);

}  // namespace proctex::synth
