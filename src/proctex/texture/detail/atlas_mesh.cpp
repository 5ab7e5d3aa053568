#include "proctex/texture/detail/atlas_mesh.h"

#include "proctex/base/parallel.h"
#include "proctex/mesh/normals.h"

namespace proctex::texture::detail {

namespace {

// Barycentric coordinates of a triangle as functions of the sample position (x right, y down,
// in samples): w_k = a[k][0] x + a[k][1] y + a[k][2] for corners 0 and 1; w_2 = 1 - w_0 - w_1.
struct ShadingPlanes {
  double a[2][3];
};

ShadingPlanes shading_planes(const Vec2f* uv, double sample_width, double sample_height) {
  double x[3], y[3];
  for (int i = 0; i < 3; ++i) {
    x[i] = static_cast<double>(uv[i][0]) * sample_width;
    y[i] = (1.0 - static_cast<double>(uv[i][1])) * sample_height;
  }
  const double area = (x[2] - x[1]) * (y[0] - y[1]) - (y[2] - y[1]) * (x[0] - x[1]);
  ShadingPlanes planes{};
  if (area == 0.0) {  // degenerate in double but not once snapped: the centroid
    planes.a[0][2] = planes.a[1][2] = 1.0 / 3.0;
    return planes;
  }
  // w_k is the edge function of the edge opposite corner k over the (signed) area.
  const double inverse = 1.0 / area;
  for (int k = 0; k < 2; ++k) {
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    planes.a[k][0] = -(y[j] - y[i]) * inverse;
    planes.a[k][1] = (x[j] - x[i]) * inverse;
    planes.a[k][2] = ((y[j] - y[i]) * x[i] - (x[j] - x[i]) * y[i]) * inverse;
  }
  return planes;
}

// Triangle t's origin and record from its barycentric planes: each scalar's value at the
// origin's centre and its change per sample are the corners' values weighted by the weights'.
void set_record(AtlasMesh& m, std::size_t t, const AtlasChannels& channels,
                const ShadingPlanes& planes) {
  const UvRasterTriangle& r = m.raster[t];
  m.origins[2 * t] = r.x0;
  m.origins[2 * t + 1] = r.y0;
  // The corners' weights at the origin's centre, and their changes per sample.
  const double ox = r.x0 + 0.5, oy = r.y0 + 0.5;
  double w[3], dx[3], dy[3];
  for (int k = 0; k < 2; ++k) {
    w[k] = planes.a[k][0] * ox + planes.a[k][1] * oy + planes.a[k][2];
    dx[k] = planes.a[k][0];
    dy[k] = planes.a[k][1];
  }
  w[2] = 1.0 - w[0] - w[1];
  dx[2] = -dx[0] - dx[1];
  dy[2] = -dy[0] - dy[1];
  if (m.stride == 0) return;  // nothing interpolated
  float* record = &m.records[t * m.stride];
  const auto put = [&](int scalar, double a, double b, double c) {
    float* out = record + 3 * scalar;
    out[0] = static_cast<float>(w[0] * a + w[1] * b + w[2] * c);
    out[1] = static_cast<float>(dx[0] * a + dx[1] * b + dx[2] * c);
    out[2] = static_cast<float>(dy[0] * a + dy[1] * b + dy[2] * c);
  };
  const mesh::TriangleMesh& mesh = m.mesh;
  const auto& corner = mesh.triangles[t];
  for (int c = 0; c < 3; ++c) {
    if (channels.p >= 0)
      put(channels.p + c, mesh.positions[corner[0]][c], mesh.positions[corner[1]][c],
          mesh.positions[corner[2]][c]);
    if (channels.n >= 0)
      put(channels.n + c, (*m.normals)[corner[0]][c], (*m.normals)[corner[1]][c],
          (*m.normals)[corner[2]][c]);
    if (channels.weights >= 0) put(channels.weights + c, c == 0, c == 1, c == 2);
  }
  if (channels.cd >= 0)
    for (int c = 0; c < 4; ++c)
      put(channels.cd + c, mesh.colors[corner[0]][c], mesh.colors[corner[1]][c],
          mesh.colors[corner[2]][c]);
}

std::size_t first_bin(const UvRasterTriangle& r, std::size_t rows_per_bin) {
  return static_cast<std::size_t>(r.y0) / rows_per_bin;
}
std::size_t end_bin(const UvRasterTriangle& r, std::size_t rows_per_bin) {
  return r.y1 > r.y0 ? static_cast<std::size_t>(r.y1 - 1) / rows_per_bin + 1 : 0;
}

}  // namespace

AtlasChannels::AtlasChannels(const ir::Program& program, bool fields, bool has_colors) {
  for (const ir::InputBinding& input : program.inputs) {
    P = P || input.name == "P" || input.name == "Pref";
    N = N || input.name == "N";
    I = I || input.name == "I";
    uv = uv || input.name == "uv";
    Cd = Cd || (input.name == "Cd" && has_colors);
  }
  // A field's filler sees the whole surface point.
  P = P || fields;
  N = N || fields;
  uv = uv || fields;
  barycentric = fields;
  const auto take = [&](bool needed, int scalars) {
    if (!needed) return -1;
    count += scalars;
    return count - scalars;
  };
  p = take(P, 3);
  n = take(N || I, 3);
  cd = take(Cd, 4);
  weights = take(barycentric, 3);
}

AtlasMesh::AtlasMesh(const mesh::TriangleMesh& mesh_in, const AtlasChannels& channels,
                     std::size_t sample_width, std::size_t sample_height,
                     std::size_t rows_per_bin, std::size_t bins, int threads)
    : mesh(mesh_in),
      raster(mesh_in.triangles.size()),
      stride(3 * static_cast<std::size_t>(channels.count)),
      records(mesh_in.triangles.size() * stride),
      origins(2 * mesh_in.triangles.size()) {
  if (mesh_in.normals.size() == mesh_in.positions.size()) {
    normals = &mesh_in.normals;
  } else if (channels.n >= 0) {
    own_normals_ = mesh::smooth_normals(mesh_in);
    normals = &own_normals_;
  }
  const std::size_t count = mesh_in.triangles.size();
  // Per chunk of triangles, how many (triangle, bin) pairs it bins: chunks bin in parallel
  // into their own ranges, which keeps every bin in triangle order.
  constexpr std::size_t kChunk = 8192;
  const std::size_t chunks = (count + kChunk - 1) / kChunk;
  std::vector<std::vector<std::size_t>> chunk_counts(chunks);
  parallel_for_chunks(count, kChunk, threads, [&](std::size_t begin, std::size_t end) {
    std::vector<std::size_t>& counts = chunk_counts[begin / kChunk];
    counts.assign(bins, 0);
    for (std::size_t t = begin; t < end; ++t) {
      const auto& tri = mesh_in.triangles[t];
      const Vec2f uv[3] = {mesh_in.uv[tri[0]], mesh_in.uv[tri[1]], mesh_in.uv[tri[2]]};
      UvRasterTriangle& r = raster[t];
      if (!setup_uv_triangle(uv[0], uv[1], uv[2], static_cast<int>(sample_width),
                             static_cast<int>(sample_height), r)) {
        r.y0 = r.y1 = 0;  // binned nowhere
        continue;
      }
      set_record(*this, t, channels,
                 shading_planes(uv, static_cast<double>(sample_width),
                                static_cast<double>(sample_height)));
      for (std::size_t b = first_bin(r, rows_per_bin); b < end_bin(r, rows_per_bin); ++b)
        ++counts[b];
    }
  });
  // Offsets: bin-major, and within a bin chunk by chunk.
  std::vector<std::size_t> offsets(chunks * bins);
  bin_start.assign(bins + 1, 0);
  std::size_t total = 0;
  for (std::size_t b = 0; b < bins; ++b) {
    bin_start[b] = total;
    for (std::size_t c = 0; c < chunks; ++c) {
      offsets[c * bins + b] = total;
      total += chunk_counts[c][b];
    }
  }
  bin_start[bins] = total;
  bin_triangles = PageBuffer<std::uint32_t>(total);
  parallel_for_chunks(count, kChunk, threads, [&](std::size_t begin, std::size_t end) {
    std::size_t* fill = &offsets[(begin / kChunk) * bins];
    for (std::size_t t = begin; t < end; ++t) {
      const UvRasterTriangle& r = raster[t];
      for (std::size_t b = first_bin(r, rows_per_bin); b < end_bin(r, rows_per_bin); ++b)
        bin_triangles[fill[b]++] = static_cast<std::uint32_t>(t);
    }
  });
}

}  // namespace proctex::texture::detail
