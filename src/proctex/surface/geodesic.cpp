#include "proctex/surface/geodesic.h"

#include <Eigen/Geometry>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>

#include "proctex/surface/weld.h"

namespace proctex::surface {

namespace {

using Eigen::Vector3d;

Vector3d v3(const Vec3f& p) { return {p[0], p[1], p[2]}; }

struct Face {
  std::array<std::uint32_t, 3> v;
  std::array<double, 3> cot;  // at each corner
  double area;
  Vector3d normal;
};

// Faces with positive area, with their cotangents.
std::vector<Face> usable_faces(const mesh::TriangleMesh& mesh) {
  std::vector<Face> faces;
  const std::size_t n = mesh.positions.size();
  for (const auto& t : mesh.triangles) {
    if (t[0] >= n || t[1] >= n || t[2] >= n) continue;
    Face f{t, {}, 0.0, {}};
    const Vector3d p[3] = {v3(mesh.positions[t[0]]), v3(mesh.positions[t[1]]), v3(mesh.positions[t[2]])};
    const Vector3d c = (p[1] - p[0]).cross(p[2] - p[0]);
    f.area = 0.5 * c.norm();
    if (!(f.area > 1e-30)) continue;
    f.normal = c / (2.0 * f.area);
    for (int k = 0; k < 3; ++k) {
      const Vector3d a = p[(k + 1) % 3] - p[k], b = p[(k + 2) % 3] - p[k];
      f.cot[static_cast<std::size_t>(k)] = a.dot(b) / a.cross(b).norm();
    }
    faces.push_back(f);
  }
  return faces;
}

// Which vertices each source reaches through faces: a component label per vertex.
std::vector<int> components(std::size_t n, const std::vector<Face>& faces) {
  std::vector<int> parent(n);
  for (std::size_t i = 0; i < n; ++i) parent[i] = static_cast<int>(i);
  const auto find = [&](int x) {
    while (parent[static_cast<std::size_t>(x)] != x)
      x = parent[static_cast<std::size_t>(x)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(x)])];
    return x;
  };
  for (const Face& f : faces)
    for (int k = 1; k < 3; ++k) parent[static_cast<std::size_t>(find(static_cast<int>(f.v[static_cast<std::size_t>(k)])))] = find(static_cast<int>(f.v[0]));
  std::vector<int> label(n);
  for (std::size_t i = 0; i < n; ++i) label[i] = find(static_cast<int>(i));
  return label;
}

std::vector<float> welded_distance(const mesh::TriangleMesh& mesh, const std::vector<Vec3f>& sources,
                                   const std::vector<bool>& region);

// The vertices on an edge that only one face has.
std::vector<bool> boundary_vertices(std::size_t n, const std::vector<Face>& faces) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
  edges.reserve(3 * faces.size());
  for (const Face& f : faces)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = f.v[static_cast<std::size_t>(k)], b = f.v[static_cast<std::size_t>((k + 1) % 3)];
      edges.emplace_back(std::min(a, b), std::max(a, b));
    }
  std::sort(edges.begin(), edges.end());
  std::vector<bool> boundary(n, false);
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    while (j < edges.size() && edges[j] == edges[i]) ++j;
    if (j - i == 1) boundary[edges[i].first] = boundary[edges[i].second] = true;
    i = j;
  }
  return boundary;
}

// x with A x = b at the vertices not fixed and x = 0 at those fixed (A symmetric positive
// definite): the system over the free vertices alone.
Eigen::VectorXd solve_with_zeros(const Eigen::SparseMatrix<double>& a, const Eigen::VectorXd& b, const std::vector<bool>& fixed) {
  const auto n = static_cast<std::size_t>(a.rows());
  if (std::find(fixed.begin(), fixed.end(), true) == fixed.end())
    return Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>(a).solve(b);
  std::vector<Eigen::Index> free_index(n, -1);
  Eigen::Index free_count = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (!fixed[i]) free_index[i] = free_count++;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(a.rows());
  if (free_count == 0) return x;
  std::vector<Eigen::Triplet<double, Eigen::Index>> entries;
  entries.reserve(static_cast<std::size_t>(a.nonZeros()));
  for (Eigen::Index column = 0; column < a.outerSize(); ++column)
    for (Eigen::SparseMatrix<double>::InnerIterator it(a, column); it; ++it) {
      const Eigen::Index r = free_index[static_cast<std::size_t>(it.row())], c = free_index[static_cast<std::size_t>(it.col())];
      if (r >= 0 && c >= 0) entries.emplace_back(r, c, it.value());
    }
  Eigen::SparseMatrix<double> reduced(free_count, free_count);
  reduced.setFromTriplets(entries.begin(), entries.end());
  Eigen::VectorXd rhs(free_count);
  for (std::size_t i = 0; i < n; ++i)
    if (free_index[i] >= 0) rhs[free_index[i]] = b[static_cast<Eigen::Index>(i)];
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(reduced);
  const Eigen::VectorXd y = solver.solve(rhs);
  for (std::size_t i = 0; i < n; ++i)
    if (free_index[i] >= 0) x[static_cast<Eigen::Index>(i)] = y[free_index[i]];
  return x;
}

}  // namespace

std::vector<float> geodesic_distance(const mesh::TriangleMesh& input, const std::vector<Vec3f>& sources) {
  return geodesic_distance(input, sources, {});
}

std::vector<float> geodesic_distance(const mesh::TriangleMesh& input, const std::vector<Vec3f>& sources,
                                     const std::vector<bool>& region) {
  // On the welded mesh, so that a uv seam is no boundary; each input vertex takes its weld's.
  const WeldedMesh welded = weld(input);
  std::vector<bool> welded_region;
  if (region.size() == input.positions.size()) {
    welded_region.assign(welded.mesh.positions.size(), false);
    for (std::size_t v = 0; v < region.size(); ++v)
      if (region[v]) welded_region[welded.remap[v]] = true;
  }
  const std::vector<float> on_welded = welded_distance(welded.mesh, sources, welded_region);
  if (on_welded.empty()) return {};
  std::vector<float> out(input.positions.size());
  for (std::size_t v = 0; v < out.size(); ++v) out[v] = on_welded[welded.remap[v]];
  return out;
}

namespace {

std::vector<float> welded_distance(const mesh::TriangleMesh& mesh, const std::vector<Vec3f>& sources,
                                   const std::vector<bool>& region) {
  const std::size_t n = mesh.positions.size();
  const std::vector<Face> faces = usable_faces(mesh);
  if (faces.empty()) return {};

  // The cotangent Laplacian (positive semi-definite: (L u)_i = 1/2 sum (cot a + cot b)(u_i - u_j)),
  // the lumped vertex areas and the mean edge length.
  using Triplet = Eigen::Triplet<double, Eigen::Index>;
  std::vector<Triplet> entries;
  entries.reserve(faces.size() * 12);
  Eigen::VectorXd area = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(n));
  double edge_sum = 0.0;
  for (const Face& f : faces)
    for (int k = 0; k < 3; ++k) {
      const auto i = static_cast<Eigen::Index>(f.v[static_cast<std::size_t>((k + 1) % 3)]);
      const auto j = static_cast<Eigen::Index>(f.v[static_cast<std::size_t>((k + 2) % 3)]);
      const double w = 0.5 * f.cot[static_cast<std::size_t>(k)];
      entries.insert(entries.end(), {Triplet(i, j, -w), Triplet(j, i, -w), Triplet(i, i, w), Triplet(j, j, w)});
      area[static_cast<Eigen::Index>(f.v[static_cast<std::size_t>(k)])] += f.area / 3.0;
      edge_sum += length(mesh.positions[static_cast<std::size_t>(i)] - mesh.positions[static_cast<std::size_t>(j)]);
    }
  Eigen::SparseMatrix<double> laplacian(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  laplacian.setFromTriplets(entries.begin(), entries.end());
  const double h = edge_sum / static_cast<double>(3 * faces.size());
  // Vertices on no face get a unit area, so that the systems stay definite; they are unreached.
  for (Eigen::Index i = 0; i < area.size(); ++i)
    if (!(area[i] > 0.0)) area[i] = h * h;
  Eigen::SparseMatrix<double> mass(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  mass.reserve(Eigen::VectorXi::Constant(static_cast<Eigen::Index>(n), 1));
  for (Eigen::Index i = 0; i < area.size(); ++i) mass.insert(i, i) = area[i];

  // The sources, each at its nearest vertex (of those on a face).
  const std::vector<int> label = components(n, faces);
  std::vector<bool> on_face(n, false);
  for (const Face& f : faces)
    for (std::uint32_t v : f.v) on_face[v] = true;
  Eigen::VectorXd heat0 = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(n));
  std::vector<std::size_t> source_vertices;
  for (const Vec3f& s : sources) {
    std::size_t best = n;
    float best_d = std::numeric_limits<float>::infinity();
    for (std::size_t i = 0; i < n; ++i) {
      if (!on_face[i]) continue;
      const Vec3f d = mesh.positions[i] - s;
      if (dot(d, d) < best_d) best_d = dot(d, d), best = i;
    }
    if (best < n) {
      heat0[static_cast<Eigen::Index>(best)] = 1.0;
      source_vertices.push_back(best);
    }
  }
  for (std::size_t i = 0; i < region.size(); ++i)
    if (region[i] && on_face[i]) {
      heat0[static_cast<Eigen::Index>(i)] = 1.0;
      source_vertices.push_back(i);
    }
  if (source_vertices.empty()) return {};

  // 1. Heat for a time t = h^2 (the paper's choice): (A + t L) u = u0. On a surface with
  //    boundaries (scans with holes, sheets), the mean of the heat with no flow through them and
  //    the heat held at 0 on them, as the paper advises: either alone bends the distance near
  //    the boundary (by 3% of a sheet's size at its far corners, with no flow alone).
  const Eigen::SparseMatrix<double> heat_system = mass + (h * h) * laplacian;
  Eigen::VectorXd heat = Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>(heat_system).solve(heat0);
  const std::vector<bool> boundary = boundary_vertices(n, faces);
  if (std::find(boundary.begin(), boundary.end(), true) != boundary.end())
    heat = 0.5 * (heat + solve_with_zeros(heat_system, heat0, boundary));
  // 2. The normalised direction of heat flow on each face, X = -grad u / |grad u|, and its
  //    integrated divergence at each vertex: 1/2 sum cot(theta_1) (e_1 . X) + cot(theta_2) (e_2 . X).
  Eigen::VectorXd divergence = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(n));
  for (const Face& f : faces) {
    const Vector3d p[3] = {v3(mesh.positions[f.v[0]]), v3(mesh.positions[f.v[1]]), v3(mesh.positions[f.v[2]])};
    Vector3d grad = Vector3d::Zero();
    for (int k = 0; k < 3; ++k)  // grad u = 1/(2A) sum u_k N x e_k, e_k the edge opposite k, counter-clockwise
      grad += heat[static_cast<Eigen::Index>(f.v[static_cast<std::size_t>(k)])] * f.normal.cross(p[(k + 2) % 3] - p[(k + 1) % 3]);
    grad /= 2.0 * f.area;
    const double length = grad.norm();
    if (!(length > 1e-300)) continue;
    const Vector3d x = -grad / length;
    for (int k = 0; k < 3; ++k) {
      const int a = (k + 1) % 3, b = (k + 2) % 3;
      const Vector3d e1 = p[a] - p[k], e2 = p[b] - p[k];
      // e1's opposite angle is at b, e2's at a.
      divergence[static_cast<Eigen::Index>(f.v[static_cast<std::size_t>(k)])] +=
          0.5 * (f.cot[static_cast<std::size_t>(b)] * e1.dot(x) + f.cot[static_cast<std::size_t>(a)] * e2.dot(x));
    }
  }
  // 3. The distance: L phi = -div (the Laplacian made definite by a touch of the mass), shifted
  //    so that each source's piece starts at 0. With a region it is held at 0 on every source
  //    instead: inside a region the heat is nearly even and its direction noise.
  std::vector<bool> fixed(n, false);
  if (!region.empty())
    for (std::size_t s : source_vertices) fixed[s] = true;
  const Eigen::VectorXd phi = solve_with_zeros(laplacian + (1e-8 * h * h) * mass, -divergence, fixed);
  std::vector<double> shift(n, std::numeric_limits<double>::infinity());
  for (std::size_t s : source_vertices) {
    double& at = shift[static_cast<std::size_t>(label[s])];
    at = std::min(at, phi[static_cast<Eigen::Index>(s)]);
  }
  std::vector<float> out(n, -1.0f);
  for (std::size_t i = 0; i < n; ++i) {
    const double base = shift[static_cast<std::size_t>(label[i])];
    if (on_face[i] && std::isfinite(base)) out[i] = static_cast<float>(std::max(0.0, phi[static_cast<Eigen::Index>(i)] - base));
  }
  return out;
}

}  // namespace

std::vector<Vec3f> geodesic_direction(const mesh::TriangleMesh& input, const std::vector<float>& distance) {
  if (distance.size() != input.positions.size()) return {};
  // On the welded mesh, so that a vertex on a uv seam sees the faces on both sides.
  const WeldedMesh welded = weld(input);
  const std::size_t n = welded.mesh.positions.size();
  std::vector<float> d(n, -1.0f);
  for (std::size_t v = 0; v < distance.size(); ++v) d[welded.remap[v]] = distance[v];
  std::vector<Vector3d> gradient(n, Vector3d::Zero()), normal(n, Vector3d::Zero());
  for (const Face& f : usable_faces(welded.mesh)) {
    const Vector3d p[3] = {v3(welded.mesh.positions[f.v[0]]), v3(welded.mesh.positions[f.v[1]]), v3(welded.mesh.positions[f.v[2]])};
    Vector3d g = Vector3d::Zero();
    bool reached = true;
    for (int k = 0; k < 3; ++k) {
      const float dk = d[f.v[static_cast<std::size_t>(k)]];
      reached = reached && dk >= 0.0f;
      g += static_cast<double>(dk) * f.normal.cross(p[(k + 2) % 3] - p[(k + 1) % 3]);
    }
    for (std::uint32_t v : f.v) {
      normal[v] += f.area * f.normal;
      if (reached) gradient[v] += 0.5 * g;  // the area times the face's gradient g / (2 area)
    }
  }
  std::vector<Vec3f> out(input.positions.size(), Vec3f{});
  for (std::size_t v = 0; v < out.size(); ++v) {
    const std::uint32_t w = welded.remap[v];
    const double nl = normal[w].norm();
    Vector3d g = gradient[w];
    if (nl > 0.0) g -= normal[w] * (g.dot(normal[w]) / (nl * nl));
    const double gl = g.norm();
    // |g| is about the vertex's area where the distance is smooth; far less where ways cancel.
    if (gl > 1e-3 * nl) out[v] = Vec3f{{float(g[0] / gl), float(g[1] / gl), float(g[2] / gl)}};
  }
  return out;
}

}  // namespace proctex::surface
