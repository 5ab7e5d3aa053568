#pragma once
// `proctex rd --mesh MESH`: reaction-diffusion grown on the mesh's surface itself (Turk 1991).
#include "cli/cell_textures.h"
#include "cli/rd_options.h"
#include "proctex/rd/model.h"
#include "proctex/surface/cells.h"

namespace proctex::cli {

// Spreads the cells, grows the model on them and writes the cells PLY (and --retile). The model
// is set up (preset, parameters) already.
void run_rd_surface(const RdArgs& args, rd::Model& model);

// A direction field for the cells: a preset (along-x|y|z: the axis; around-x|y|z: circles about
// the axis through the cells' centre) or a PTL texture's `out vec3 direction`, projected onto
// each cell's tangent plane and normalised. UserError naming --direction otherwise.
void check_direction_preset(const std::string& spec);
std::vector<Vec3f> direction_field(const std::string& spec, const surface::CellGraph& cells, int threads,
                                   const CellSurface& surface = {});

}  // namespace proctex::cli
