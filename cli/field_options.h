#pragma once
// --field [INPUT=]CELLS.ply:PROPERTY, for render and bake; and the options of the geometry
// inputs (surface/geometry_inputs.h), --curvature-scale and --geodesic-from, for render, bake,
// rd and synth.
#include <string>
#include <utility>
#include <vector>

#include "proctex/base/vec.h"
#include "proctex/mesh/mesh.h"
#include "proctex/surface/field_files.h"
#include "proctex/surface/geometry_inputs.h"

namespace proctex::cli {

// INPUT defaults to PROPERTY. UserError naming --field for a malformed value or a missing file.
surface::FieldRequest parse_field(const std::string& text);

// Each --geodesic-from X,Y,Z as a point. UserError naming the option for a malformed one.
std::vector<Vec3f> parse_geodesic_sources(const std::vector<std::string>& texts);

// The curvature (averaged over `curvature_scale`) and geodesic distance at the mesh's vertices,
// as far as `inputs` read them. UserError starting with `owner` when the texture reads the
// distance and no --geodesic-from is given.
surface::MeshGeometry mesh_geometry(const mesh::TriangleMesh& mesh,
                                    const std::vector<std::pair<std::string, surface::GeometryInput>>& inputs,
                                    float curvature_scale, const std::vector<std::string>& geodesic_from,
                                    const std::string& owner);

}  // namespace proctex::cli
