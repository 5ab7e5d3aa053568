#pragma once
// Baking a texture into a mesh's UV atlas: every texel shaded at the surface point its uv
// belongs to, so the image can be mapped back onto the mesh (a game engine's or a renderer's
// texture map).
//
// Texel (i, j), j = 0 the top row, has its centre at u = (i + 0.5) / W, v = 1 - (j + 0.5) / H, as
// bake.h's pixels. With spp = n each texel holds n x n samples at its sub-texel centres. A sample
// belongs to the mesh triangle whose UV triangle covers its centre (detail/uv_raster.h: exact
// edge functions and a tie rule, so triangles sharing an edge or a corner in UV cover a centre on
// it once; where UV triangles overlap, the lowest-numbered triangle wins; uv outside [0, 1] is
// not wrapped). It is shaded at the point of that triangle with those barycentric coordinates:
//   P = Pref = the interpolated position (object space), N = the interpolated vertex normal,
//   normalised (the mesh's normals, or mesh::smooth_normals when it has none), uv = the sample's
//   uv, I = -N (the surface seen head-on), Cd = the interpolated vertex colour (white without);
// only the inputs the program reads are computed (detail/atlas_mesh.h: plane equations).
// A texel is the mean of its covered samples (colour, and alpha times opacity): a texel that a
// triangle's edge crosses gets the surface's colour, not a blend with the background. Texels
// with no covered sample are the gutter's (below) or transparent black.
//
// Derivatives. Samples are shaded in 2x2 quads of the sample grid (lanes (x, y), (x+1, y),
// (x, y+1), (x+1, y+1), window y up, as bake.h), so dFdx, dFdy and fwidth are the change of a
// value to the next sample across and up. A quad is shaded when any of its samples is covered;
// its uncovered samples are helper lanes, as on a GPU: placed on the plane of the triangle of the
// quad's first covered sample (barycentric coordinates extrapolated past its edges), shaded, and
// dropped. Samples of one quad on different triangles each use their own triangle, which is the
// right difference wherever the atlas is continuous across the shared edge; across a UV seam
// that two charts touch on, derivatives are differences between unrelated surface points.
//
// Gutter. Rasterised atlases bleed: bilinear and mip-mapped lookups near a chart's border read
// texels outside it. `gutter` rings of uncovered texels around the covered ones are filled by
// dilation: ring by ring, each uncovered texel with covered (or already filled) 8-neighbours gets
// their mean RGBA. Texels beyond are (0, 0, 0, 0).
//
// Results do not depend on the thread count.
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "proctex/image/image.h"
#include "proctex/mesh/mesh.h"
#include "proctex/texture/texture.h"
#include "proctex/vm/parameter_values.h"

namespace proctex::texture {

// Limits (check_atlas_options). A side of 65536 texels at 64 x 64 samples is a sample grid of
// 2^22 a side, what the rasteriser's fixed point has room for.
inline constexpr int kMaxAtlasSide = 65536;
inline constexpr std::int64_t kMaxAtlasTexels = std::int64_t{1} << 28;  // 16384 x 16384
inline constexpr int kMaxAtlasSpp = 64;
inline constexpr int kMaxAtlasGutter = 4096;

// The surface points of one batch, handed to AtlasOptions::fill_fields before it is shaded.
// Lane k is sample k of the batch; every plane has `count` floats.
struct SurfaceBatch {
  std::size_t count = 0;
  const float* P[3] = {};  // object space
  const float* N[3] = {};  // unit normals
  const float* uv[2] = {};
  const std::uint32_t* triangle = nullptr;  // the mesh triangle of each lane
  const float* barycentric[3] = {};         // weights of the triangle's corners (sum 1)
  // Per lane: 1 for a covered sample, 0 for a helper lane (its result is dropped).
  const std::uint8_t* covered = nullptr;
};

struct AtlasOptions {
  int width = 2048;
  int height = 2048;
  int spp = 1;     // n: n x n samples per texel
  int gutter = 4;  // rings of texels filled around the covered ones
  int threads = 0;  // 0: all hardware threads
  float time = 0.0f;
  std::uint64_t max_iterations = 1'000'000;
  bool reference = false;  // use the scalar reference executor (tests)
  // Surface fields (vm::ShadingBatch::fields) the caller supplies, e.g. a reaction-diffusion
  // chemical stored at a mesh's cells: for every batch, fill_fields gets the batch's surface
  // points and one plane of points.count floats per name (owned by the baker), and fills them.
  // It is called from the thread that shades the batch, so from several threads at once.
  std::vector<std::string> fields;
  std::function<void(const SurfaceBatch& points, std::span<float* const> planes)> fill_fields;
  // Only rows [first_row, first_row + row_count) of the atlas (a band of a job split over
  // machines): AtlasImage holds just them, the same bits as those rows of the whole atlas, gutter
  // included (the rows within `gutter` of the band are baked too, for it). row_count 0: all.
  int first_row = 0, row_count = 0;
};

struct AtlasImage {
  image::Image image;  // width x height RGBA (x row_count, for a band)
  // Per texel (row-major, row 0 at the top): how many of its samples a triangle covers
  // (0 .. spp^2). Gutter texels count 0.
  std::vector<std::uint16_t> covered_samples;
  std::size_t covered_texels = 0;  // texels with at least one covered sample
  // Samples that more than one UV triangle covers (overlapping or mirrored-onto-itself charts);
  // 0 for a proper atlas.
  std::size_t overlapping_samples = 0;
};

// Throws UserError for options out of range. Each message starts with the option's name and
// value ("size 0x8: ...", "spp 0: ...", "gutter -1: ..."), so a command line can put its flag
// prefix in front. (Fields without fill_fields are std::invalid_argument: a caller's bug.)
void check_atlas_options(const AtlasOptions& options);

// Throws UserError, the message starting with `mesh_name`, for a mesh that cannot be baked: no
// uv, uv or positions of the wrong count, uv not finite or out of range, a triangle naming a
// vertex that does not exist.
void check_atlas_mesh(const mesh::TriangleMesh& mesh, const std::string& mesh_name);

// Checks the options and the mesh (above), then bakes. Also throws UserError for run-time errors
// of the program (a loop over its budget).
AtlasImage bake_atlas(const Texture& texture, const vm::ParameterValues& parameters,
                      const mesh::TriangleMesh& mesh, const AtlasOptions& options,
                      const std::string& mesh_name = "mesh");

// As bake_atlas(), into `atlas`, whose storage is reused when it already has the size (faulting
// in a fresh 64 MB image costs, on some machines, as much as baking a simple texture into it).
void bake_atlas_into(const Texture& texture, const vm::ParameterValues& parameters,
                     const mesh::TriangleMesh& mesh, const AtlasOptions& options,
                     AtlasImage& atlas, const std::string& mesh_name = "mesh");

// The gutter's dilation on its own: fills up to `rings` rings of texels around those with
// covered_samples > 0 (image RGBA, covered_samples one per texel); returns the texels filled.
std::size_t fill_gutter(image::Image& image, const std::vector<std::uint16_t>& covered_samples,
                        int rings, int threads = 0);

}  // namespace proctex::texture
