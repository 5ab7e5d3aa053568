#pragma once
// Whether an exemplar tiles seamlessly (many texture libraries' patterns do). Such an exemplar is
// treated as a torus: its pyramid and neighbourhoods wrap, and a patch may run off one edge and
// on at the other, so no seam lines appear where patches would otherwise have to end.
#include "proctex/image/image.h"
#include "proctex/synth/pyramid.h"

namespace proctex::synth {

// Edges::wrap when the differences across the wrap, in both directions, are no larger than
// twice the mean difference between neighbouring pixels inside; otherwise Edges::mirror.
Edges exemplar_edges(const image::Image& exemplar);

}  // namespace proctex::synth
