#pragma once
// The default method, after Lefebvre and Hoppe (2005, "Parallel Controllable Texture
// Synthesis") in appearance space (2006), with Ashikhmin's (2001) and Tong et al.'s (2002)
// coherent candidates. Coarse to fine, each level:
//   1. upsample: each pixel's coordinate doubles, its four children take the four exemplar pixels
//      under it, so patches of the coarser level carry on;
//   2. jitter (all but the two finest levels): coordinates move by a hashed offset, so the output
//      does not repeat the exemplar;
//   3. correct: passes in which each pixel takes, of the candidates its 3x3 neighbours propose
//      (the pixel that continues each neighbour's patch, and that pixel's k most similar), the
//      one whose appearance neighbourhood best matches the output's around it. Each pass is four
//      sub-passes over the pixels of one parity of (x, y), which read only pixels of other
//      parities: the sub-pass is parallel and its result does not depend on the order.
#include "proctex/synth/synthesis.h"

namespace proctex::synth {

CoordMap synthesize_coherence(const image::Image& exemplar, const SynthOptions& options, int levels);

}  // namespace proctex::synth
