#pragma once
// The meshes and pictures of `proctex surface`, the seed's figure of Turk (1991): the mesh, its
// random points, the relaxed points and their Voronoi cells. The points are drawn as small dark
// discs in their tangent planes over the light surface, the cells as their polygons fanned into
// triangles, one colour each. Every picture uses one framing, fitted to the mesh as `proctex
// render --object MESH` fits it, so the four line up.
#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "proctex/base/transform.h"
#include "proctex/base/vec.h"
#include "proctex/mesh/mesh.h"
#include "proctex/surface/cells.h"

namespace proctex::cli {

// A triangle mesh with normals and 8-bit RGB vertex colours, as surface::write_mesh_ply takes it.
struct ColouredMesh {
  std::vector<Vec3f> positions, normals;
  std::vector<std::uint8_t> colors;  // 3 per vertex
  std::vector<std::array<std::uint32_t, 3>> triangles;

  void write_ply(const std::filesystem::path& path) const;
};

// Each cell's polygon fanned from its site, the corners lifted to site + x u + y v, flat in one
// colour per cell: a colour of a 12-colour palette picked by a hash of the cell's index among
// those its already coloured neighbours do not have (so neighbours differ wherever a cell has
// fewer than 12 neighbours).
ColouredMesh cell_mesh(const surface::CellGraph& cells, const std::vector<surface::CellPolygon>& polygons);

// `mesh` in a light colour with a dark disc of radius `radius` at each point, in the point's
// tangent plane (normal `normals[i]`), lifted off the surface by a tenth of the radius.
ColouredMesh dotted_mesh(const mesh::TriangleMesh& mesh, const std::vector<Vec3f>& points,
                         const std::vector<Vec3f>& normals, float radius);

// The transform `proctex render` gives a fitted mesh: largest extent 2, centred on the y axis,
// its bottom on the default ground y = -1.
Affine fit_transform(const mesh::TriangleMesh& mesh);

struct FigureOptions {
  int width = 512, height = 512;
  int threads = 0;
  Affine fit;  // fit_transform of the original mesh
};

// Renders meshes from PLY files, placed by options.fit, on `proctex render`'s ground (y = -1),
// seen from -x, +z and a little above (the bunny's face, three-quarter). The renderer reads
// meshes and textures from files, so it keeps a scratch folder (removed with it) for the
// vertex-colour texture and for the meshes that are shown but not written as stages.
class FigureRenderer {
 public:
  explicit FigureRenderer(FigureOptions options);
  ~FigureRenderer();
  FigureRenderer(const FigureRenderer&) = delete;
  FigureRenderer& operator=(const FigureRenderer&) = delete;

  // A path in the scratch folder.
  std::filesystem::path scratch(const std::string& name) const { return scratch_ / name; }
  // Renders `ply` into the PNG `png` (written atomically). With `vertex_colours` the surface
  // shows the file's vertex colours, else a plain light grey.
  void render(const std::filesystem::path& ply, bool vertex_colours, const std::filesystem::path& png) const;
  double seconds() const { return seconds_; }

 private:
  FigureOptions options_;
  std::filesystem::path scratch_, colour_texture_;
  mutable double seconds_ = 0.0;
};

}  // namespace proctex::cli
