#include "proctex/surface/curvature.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <numbers>
#include <utility>

#include "proctex/surface/spatial_grid.h"
#include "proctex/surface/weld.h"

namespace proctex::surface {

namespace {

// Doubles inside: cotangents of thin triangles and differences of nearby normals lose too much
// in float.
using D3 = std::array<double, 3>;
D3 d3(const Vec3f& v) { return {v[0], v[1], v[2]}; }
D3 operator-(const D3& a, const D3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
D3 operator+(const D3& a, const D3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
D3 operator*(const D3& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
double dot(const D3& a, const D3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
D3 cross(const D3& a, const D3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double norm(const D3& a) { return std::sqrt(dot(a, a)); }
D3 unit(const D3& a) {
  const double l = norm(a);
  return l > 0.0 ? a * (1.0 / l) : D3{0.0, 0.0, 0.0};
}

// A symmetric tensor in 3D: the shape operator as a map of tangent vectors.
using Tensor = std::array<double, 6>;  // xx, xy, xz, yy, yz, zz

void add_outer(Tensor& t, const D3& a, const D3& b, double w) {  // t += w (a b^T + b a^T) / 2
  t[0] += w * a[0] * b[0];
  t[1] += w * 0.5 * (a[0] * b[1] + a[1] * b[0]);
  t[2] += w * 0.5 * (a[0] * b[2] + a[2] * b[0]);
  t[3] += w * a[1] * b[1];
  t[4] += w * 0.5 * (a[1] * b[2] + a[2] * b[1]);
  t[5] += w * a[2] * b[2];
}

double form(const Tensor& t, const D3& a, const D3& b) {  // a^T t b
  return a[0] * (t[0] * b[0] + t[1] * b[1] + t[2] * b[2]) + a[1] * (t[1] * b[0] + t[3] * b[1] + t[4] * b[2]) +
         a[2] * (t[2] * b[0] + t[4] * b[1] + t[5] * b[2]);
}

// The rotation taking unit `from` to unit `to` applied to v (Rodrigues), as Rusinkiewicz turns a
// face's frame into a vertex's tangent plane.
D3 turn(const D3& v, const D3& from, const D3& to) {
  const D3 axis = cross(from, to);
  const double s = norm(axis), c = dot(from, to);
  if (s < 1e-12) return c > 0.0 ? v : v * -1.0;
  const D3 k = axis * (1.0 / s);
  return v * c + cross(k, v) * s + k * (dot(k, v) * (1.0 - c));
}

// A tangent basis of the plane of unit n.
std::pair<D3, D3> tangent_basis(const D3& n) {
  const D3 helper = std::abs(n[0]) < 0.9 ? D3{1.0, 0.0, 0.0} : D3{0.0, 1.0, 0.0};
  const D3 t1 = unit(cross(helper, n));
  return {t1, cross(n, t1)};
}

struct VertexSums {
  double area = 0.0;        // mixed Voronoi area
  double angles = 0.0;      // sum of the corner angles
  D3 laplacian{0.0, 0.0, 0.0};  // sum of cot (p_j - p_i)
  Tensor shape{};           // area-weighted shape operators of the faces, in the tangent plane
  double shape_weight = 0.0;
  bool boundary = false;
};

std::vector<D3> vertex_normals(const mesh::TriangleMesh& mesh) {
  std::vector<D3> normals(mesh.positions.size(), D3{0.0, 0.0, 0.0});
  if (mesh.normals.size() == mesh.positions.size()) {
    for (std::size_t i = 0; i < normals.size(); ++i) normals[i] = unit(d3(mesh.normals[i]));
    return normals;
  }
  // Max's weights (1999): each face's normal weighed by its angle's sine over its two edges'
  // lengths at the vertex, which is exact for vertices on a sphere; area weights bias the normals
  // at irregular vertices by O(h), as much as the normals' differences along an edge.
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      const D3 p = d3(mesh.positions[t[static_cast<std::size_t>(k)]]);
      const D3 a = d3(mesh.positions[t[static_cast<std::size_t>((k + 1) % 3)]]) - p;
      const D3 b = d3(mesh.positions[t[static_cast<std::size_t>((k + 2) % 3)]]) - p;
      const double w = dot(a, a) * dot(b, b);
      if (w > 0.0) normals[t[static_cast<std::size_t>(k)]] = normals[t[static_cast<std::size_t>(k)]] + cross(a, b) * (1.0 / w);
    }
  for (D3& n : normals) n = unit(n);
  return normals;
}

// Which vertices lie on an edge that only one face uses.
std::vector<bool> boundary_vertices(const mesh::TriangleMesh& mesh) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> uses;
  for (const auto& t : mesh.triangles)
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t a = t[static_cast<std::size_t>(e)], b = t[static_cast<std::size_t>((e + 1) % 3)];
      ++uses[{std::min(a, b), std::max(a, b)}];
    }
  std::vector<bool> boundary(mesh.positions.size(), false);
  for (const auto& [edge, count] : uses)
    if (count == 1) boundary[edge.first] = boundary[edge.second] = true;
  return boundary;
}

// One face's contributions to its three vertices.
void add_face(const mesh::TriangleMesh& mesh, const std::vector<D3>& normals, const std::array<std::uint32_t, 3>& t,
              std::vector<VertexSums>& sums) {
  const D3 p[3] = {d3(mesh.positions[t[0]]), d3(mesh.positions[t[1]]), d3(mesh.positions[t[2]])};
  const D3 face = cross(p[1] - p[0], p[2] - p[0]);
  const double area = 0.5 * norm(face);
  if (!(area > 1e-30)) return;
  double angle[3], cot[3];
  for (int k = 0; k < 3; ++k) {
    const D3 a = p[(k + 1) % 3] - p[k], b = p[(k + 2) % 3] - p[k];
    angle[k] = std::atan2(norm(cross(a, b)), dot(a, b));
    cot[k] = dot(a, b) / norm(cross(a, b));
  }
  // The mixed area (Meyer et al.): Voronoi regions of a non-obtuse face, else half of the face to
  // the obtuse corner and a quarter to each other.
  const bool obtuse = angle[0] > std::numbers::pi / 2 || angle[1] > std::numbers::pi / 2 || angle[2] > std::numbers::pi / 2;
  double share[3];
  for (int k = 0; k < 3; ++k) {
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    if (!obtuse) {
      const D3 ei = p[i] - p[k], ej = p[j] - p[k];
      share[k] = (dot(ei, ei) * cot[j] + dot(ej, ej) * cot[i]) / 8.0;
    } else {
      share[k] = angle[k] > std::numbers::pi / 2 ? area / 2.0 : area / 4.0;
    }
  }
  for (int k = 0; k < 3; ++k) {
    VertexSums& s = sums[t[static_cast<std::size_t>(k)]];
    s.area += share[k];
    s.angles += angle[k];
    // Corner k's cotangent weighs the opposite edge (i, j).
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    sums[t[static_cast<std::size_t>(i)]].laplacian = sums[t[static_cast<std::size_t>(i)]].laplacian + (p[j] - p[i]) * cot[k];
    sums[t[static_cast<std::size_t>(j)]].laplacian = sums[t[static_cast<std::size_t>(j)]].laplacian + (p[i] - p[j]) * cot[k];
  }
  // The face's shape operator (Rusinkiewicz): II (e.u, e.v) = (dn.u, dn.v) along each edge e,
  // dn the difference of the normals at its ends, solved in the least-squares sense.
  const D3 nf = unit(face), u = unit(p[1] - p[0]), v = cross(nf, u);
  double m[3][3] = {}, r[3] = {};
  for (int k = 0; k < 3; ++k) {
    const int a = (k + 1) % 3, b = (k + 2) % 3;
    const D3 e = p[b] - p[a], dn = normals[t[static_cast<std::size_t>(b)]] - normals[t[static_cast<std::size_t>(a)]];
    const double eu = dot(e, u), ev = dot(e, v), nu = dot(dn, u), nv = dot(dn, v);
    // Rows (eu, ev, 0) . (l, m, n) = nu and (0, eu, ev) . (l, m, n) = nv.
    const double rows[2][3] = {{eu, ev, 0.0}, {0.0, eu, ev}}, rhs[2] = {nu, nv};
    for (int q = 0; q < 2; ++q)
      for (int x = 0; x < 3; ++x) {
        r[x] += rows[q][x] * rhs[q];
        for (int y = 0; y < 3; ++y) m[x][y] += rows[q][x] * rows[q][y];
      }
  }
  // Solve the 3x3 normal equations by Cramer's rule.
  auto det3 = [](const double a[3][3]) {
    return a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
           a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
  };
  const double det = det3(m);
  if (!(std::abs(det) > 1e-300)) return;
  double lmn[3];
  for (int x = 0; x < 3; ++x) {
    double mx[3][3];
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) mx[a][b] = b == x ? r[a] : m[a][b];
    lmn[x] = det3(mx) / det;
  }
  for (int k = 0; k < 3; ++k) {
    const std::uint32_t vi = t[static_cast<std::size_t>(k)];
    const D3& n = normals[vi];
    if (dot(n, n) == 0.0) continue;
    const D3 uu = turn(u, nf, n), vv = turn(v, nf, n);
    Tensor& s = sums[vi].shape;
    add_outer(s, uu, uu, share[k] * lmn[0]);
    add_outer(s, uu, vv, 2.0 * share[k] * lmn[1]);
    add_outer(s, vv, vv, share[k] * lmn[2]);
    sums[vi].shape_weight += share[k];
  }
}

// k1 >= k2 and k1's direction from a tangent-plane tensor.
Curvature principal(const Tensor& shape, const D3& n) {
  const auto [t1, t2] = tangent_basis(n);
  const double a = form(shape, t1, t1), b = form(shape, t1, t2), c = form(shape, t2, t2);
  const double mean = 0.5 * (a + c), half = std::sqrt(0.25 * (a - c) * (a - c) + b * b);
  Curvature out;
  out.k1 = static_cast<float>(mean + half);
  out.k2 = static_cast<float>(mean - half);
  const double phi = 0.5 * std::atan2(2.0 * b, a - c);  // the angle of k1's eigenvector from t1
  const D3 d = t1 * std::cos(phi) + t2 * std::sin(phi);
  out.direction = Vec3f{{static_cast<float>(d[0]), static_cast<float>(d[1]), static_cast<float>(d[2])}};
  return out;
}

std::vector<Curvature> welded_curvature(const mesh::TriangleMesh& mesh, const CurvatureOptions& options);

}  // namespace

std::vector<Curvature> vertex_curvature(const mesh::TriangleMesh& input, const CurvatureOptions& options) {
  // On the welded mesh, so that a uv seam is no boundary; each input vertex takes its weld's.
  const WeldedMesh welded = weld(input);
  const std::vector<Curvature> on_welded = welded_curvature(welded.mesh, options);
  std::vector<Curvature> out(input.positions.size());
  for (std::size_t v = 0; v < out.size(); ++v) out[v] = on_welded[welded.remap[v]];
  return out;
}

namespace {

std::vector<Curvature> welded_curvature(const mesh::TriangleMesh& mesh, const CurvatureOptions& options) {
  const std::size_t n = mesh.positions.size();
  const std::vector<D3> normals = vertex_normals(mesh);
  std::vector<VertexSums> sums(n);
  for (const auto& t : mesh.triangles)
    if (t[0] < n && t[1] < n && t[2] < n) add_face(mesh, normals, t, sums);
  const std::vector<bool> boundary = boundary_vertices(mesh);

  // Each vertex's own estimates: the tensors normalised, mean and Gaussian per area.
  std::vector<double> mean(n, 0.0), gaussian(n, 0.0);
  std::vector<Tensor> shape(n, Tensor{});
  for (std::size_t i = 0; i < n; ++i) {
    const VertexSums& s = sums[i];
    if (s.shape_weight > 0.0)
      for (int k = 0; k < 6; ++k) shape[i][static_cast<std::size_t>(k)] = s.shape[static_cast<std::size_t>(k)] / s.shape_weight;
    if (!(s.area > 0.0)) continue;
    if (boundary[i]) {
      const Curvature c = principal(shape[i], normals[i]);
      mean[i] = 0.5 * (c.k1 + c.k2);
      gaussian[i] = static_cast<double>(c.k1) * c.k2;
    } else {
      mean[i] = -0.5 * dot(s.laplacian * (1.0 / (2.0 * s.area)), normals[i]);
      gaussian[i] = (2.0 * std::numbers::pi - s.angles) / s.area;
    }
  }

  std::vector<Curvature> out(n);
  const float reach = options.scale;
  SpatialGrid grid;
  if (reach > 0.0f) grid = SpatialGrid(mesh.positions, reach);
  for (std::size_t i = 0; i < n; ++i) {
    double h = mean[i], k = gaussian[i];
    Tensor t = shape[i];
    if (reach > 0.0f) {
      // Area-weighted means over the vertices within reach that face the same way, their tensors
      // turned into this vertex's tangent plane.
      double w_sum = 0.0, h_sum = 0.0, k_sum = 0.0;
      Tensor t_sum{};
      grid.for_each_near(mesh.positions[i], reach, [&](std::uint32_t j, float) {
        const double w = sums[j].area;
        if (!(w > 0.0) || dot(normals[j], normals[i]) <= 0.0) return;
        w_sum += w;
        h_sum += w * mean[j];
        k_sum += w * gaussian[j];
        const auto [a, b] = tangent_basis(normals[j]);
        const D3 ta = turn(a, normals[j], normals[i]), tb = turn(b, normals[j], normals[i]);
        add_outer(t_sum, ta, ta, w * form(shape[j], a, a));
        add_outer(t_sum, ta, tb, 2.0 * w * form(shape[j], a, b));
        add_outer(t_sum, tb, tb, w * form(shape[j], b, b));
      });
      if (w_sum > 0.0) {
        h = h_sum / w_sum;
        k = k_sum / w_sum;
        for (int q = 0; q < 6; ++q) t[static_cast<std::size_t>(q)] = t_sum[static_cast<std::size_t>(q)] / w_sum;
      }
    }
    if (dot(normals[i], normals[i]) == 0.0) continue;
    out[i] = principal(t, normals[i]);
    out[i].mean = static_cast<float>(h);
    out[i].gaussian = static_cast<float>(k);
  }
  return out;
}

}  // namespace

Curvature interpolate_curvature(const Curvature& a, const Curvature& b, const Curvature& c, float wa, float wb, float wc,
                                const Vec3f& normal) {
  Curvature out;
  out.mean = wa * a.mean + wb * b.mean + wc * c.mean;
  out.gaussian = wa * a.gaussian + wb * b.gaussian + wc * c.gaussian;
  out.k1 = wa * a.k1 + wb * b.k1 + wc * c.k1;
  out.k2 = wa * a.k2 + wb * b.k2 + wc * c.k2;
  const float sb = proctex::dot(a.direction, b.direction) < 0.0f ? -1.0f : 1.0f;
  const float sc = proctex::dot(a.direction, c.direction) < 0.0f ? -1.0f : 1.0f;
  Vec3f d = a.direction * wa + b.direction * (wb * sb) + c.direction * (wc * sc);
  d = d - normal * proctex::dot(d, normal);
  const float l = length(d);
  if (l > 0.0f) out.direction = d * (1.0f / l);
  return out;
}

}  // namespace proctex::surface
