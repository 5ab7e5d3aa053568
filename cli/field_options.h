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

// The geodesic distance's sources: each --geodesic-from X,Y,Z a point, each --geodesic-from
// REGION.ptl a texture marking a region (texture/region.h).
struct GeodesicSources {
  std::vector<Vec3f> points;
  std::vector<std::string> regions;  // paths of PTL textures
};

// UserError naming the option for a malformed point or a missing texture.
GeodesicSources parse_geodesic_sources(const std::vector<std::string>& texts);

// Whether each of the mesh's vertices is in one of the regions (texture/region.h; empty when
// there are none), at the mesh's normals or its smooth ones.
std::vector<bool> geodesic_region(const mesh::TriangleMesh& mesh, const std::vector<std::string>& regions);

// UserError naming --curvature-scale unless it is a finite distance >= 0.
void check_curvature_scale(float scale);

// The curvature (averaged over `curvature_scale`) and geodesic distance at the mesh's vertices,
// as far as `inputs` read them. UserError starting with `owner` when the texture reads the
// distance and no --geodesic-from is given.
surface::MeshGeometry mesh_geometry(const mesh::TriangleMesh& mesh,
                                    const std::vector<std::pair<std::string, surface::GeometryInput>>& inputs,
                                    float curvature_scale, const std::vector<std::string>& geodesic_from,
                                    const std::string& owner);

}  // namespace proctex::cli
