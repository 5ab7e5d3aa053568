#pragma once
// A mesh made ready for atlas bakes (texture/atlas.h) on one sample grid: each triangle set up
// for the exact rasteriser (uv_raster.h) and for interpolation, and the triangles binned by
// bands of sample rows.
//
// Interpolation is by plane equations, as on a GPU. A triangle's record holds, for each
// interpolated scalar, its value at the centre of the triangle's `origin` sample (the first
// sample of its bounding box, in integers, so that offsets from it are exact) and its change per
// sample across (x) and down (y); a sample's value is value + ddx dx + ddy dy, in float. The
// planes come from the unsnapped uv in double, so only the final floats round. Outside the
// triangle (a quad's helper lanes) the same planes extrapolate.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "proctex/base/page_buffer.h"
#include "proctex/base/vec.h"
#include "proctex/ir/program.h"
#include "proctex/mesh/mesh.h"
#include "proctex/texture/detail/uv_raster.h"

namespace proctex::texture::detail {

// The inputs a program reads (and a field filler sees), so that nothing else is computed, and
// where each interpolated quantity lies in a triangle's record.
struct AtlasChannels {
  bool P = false, N = false, I = false, uv = false, Cd = false, barycentric = false;
  int p = -1, n = -1, cd = -1, weights = -1;  // first scalar of each in a record, or -1
  int count = 0;                              // interpolated scalars

  // P covers Pref; I needs N; `fields` (a filler is set) asks for P, N, uv and barycentric
  // weights; Cd only when the mesh has colours (otherwise the executor's default, white).
  AtlasChannels(const ir::Program& program, bool fields, bool has_colors);
};

struct AtlasMesh {
  // The mesh must pass check_atlas_mesh. Bin b holds the triangles whose sample rows meet
  // [b rows_per_bin, (b + 1) rows_per_bin), in triangle order.
  AtlasMesh(const mesh::TriangleMesh& mesh, const AtlasChannels& channels,
            std::size_t sample_width, std::size_t sample_height, std::size_t rows_per_bin,
            std::size_t bins, int threads);

  const mesh::TriangleMesh& mesh;
  const std::vector<Vec3f>* normals = nullptr;  // the mesh's, or smooth ones (when N is needed)
  // The big arrays are fresh huge pages (PageBuffer): on the virtual machines this runs on,
  // first touching 4 KiB pages costs more than the set-up itself.
  PageBuffer<UvRasterTriangle> raster;  // per triangle; rows y0 = y1 = 0 when it covers nothing
  std::size_t stride = 0;               // floats per record: 3 per interpolated scalar
  PageBuffer<float> records;            // value, ddx, ddy per scalar, in AtlasChannels' layout
  PageBuffer<std::int32_t> origins;     // x, y per triangle
  std::vector<std::size_t> bin_start;   // bins + 1 offsets into bin_triangles
  PageBuffer<std::uint32_t> bin_triangles;

 private:
  std::vector<Vec3f> own_normals_;
};

}  // namespace proctex::texture::detail
