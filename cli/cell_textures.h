#pragma once
// A texture evaluated at the cells of a surface, for what `proctex rd --mesh` reads from PTL: a
// diffusion map (the colour's luminance) and a direction field (`out vec3 direction`). Each
// cell is shaded at P = Pref = its site, N = the surface's normal there, and with the surface's
// curvature and geodesic distance for a texture that reads them (surface/geometry_inputs.h).
#include <string>
#include <vector>

#include "proctex/base/vec.h"
#include "proctex/surface/cells.h"
#include "proctex/surface/surface_mesh.h"
#include "proctex/texture/texture.h"

namespace proctex::cli {

// The surface the cells lie on, for textures that read its curvature or geodesic distance.
struct CellSurface {
  const surface::SurfaceMesh* mesh = nullptr;
  float curvature_scale = 0.0f;           // --curvature-scale
  std::vector<std::string> geodesic_from;  // --geodesic-from X,Y,Z each
};

// Luminance 0.2126 R + 0.7152 G + 0.0722 B of the texture's colour at each cell.
std::vector<float> luminance_at_cells(const texture::Texture& texture, const surface::CellGraph& cells,
                                      int threads, const CellSurface& surface = {});

// UserError naming the texture when it has no `out vec3 direction`.
void check_direction_output(const texture::Texture& texture);

// The texture's `out vec3 direction` at each cell, projected onto the tangent plane and
// normalised (zero where it is normal to the surface). UserError when the texture has no such
// output.
std::vector<Vec3f> direction_at_cells(const texture::Texture& texture, const surface::CellGraph& cells,
                                      int threads, const CellSurface& surface = {});

}  // namespace proctex::cli
