#include "proctex/surface/cells.h"

#include <algorithm>
#include <cmath>

#include "proctex/base/parallel.h"
#include "proctex/base/transform.h"
#include "proctex/surface/relax.h"
#include "proctex/surface/spatial_grid.h"

namespace proctex::surface {
namespace {

// How far a cell looks for neighbours, in repulsion radii: past the farthest Voronoi neighbour
// of relaxed points (~1.9 spacings), with room for the uneven ones. Candidates sorted by distance
// stop clipping once they are farther than twice the cell's radius, so the reach costs little.
constexpr float kReach = 1.25f;

struct Entry {
  std::uint32_t j;
  float length, distance;
};

// The convex polygon of a cell, with the label of each edge (edge k runs from corner k to
// corner k + 1): the neighbour whose bisector made it, or kNone for the outer bound and rims.
struct Polygon {
  std::vector<Vec2f> corners;
  std::vector<std::uint32_t> labels;

  // Keeps the side dot(x, m) <= c.
  void clip(Vec2f m, float c, std::uint32_t label, Polygon& out) const {
    out.corners.clear();
    out.labels.clear();
    const std::size_t count = corners.size();
    for (std::size_t k = 0; k < count; ++k) {
      const Vec2f a = corners[k], b = corners[(k + 1) % count];
      const float da = dot(a, m) - c, db = dot(b, m) - c;
      if (da <= 0.0f) {
        out.corners.push_back(a);
        out.labels.push_back(labels[k]);
        if (db > 0.0f) {
          out.corners.push_back(a + (b - a) * (da / (da - db)));
          out.labels.push_back(label);
        }
      } else if (db <= 0.0f) {
        out.corners.push_back(a + (b - a) * (da / (da - db)));
        out.labels.push_back(labels[k]);
      }
    }
  }
  float radius2() const {
    float r = 0.0f;
    for (const Vec2f& p : corners) r = std::max(r, dot(p, p));
    return r;
  }
  float area() const {
    float a = 0.0f;
    for (std::size_t k = 0; k < corners.size(); ++k) {
      const Vec2f p = corners[k], q = corners[(k + 1) % corners.size()];
      a += p[0] * q[1] - p[1] * q[0];
    }
    return 0.5f * std::fabs(a);
  }
};

// A marker per triangle for the walk over the triangles near a point, reset by generation.
struct Marks {
  std::vector<std::uint32_t> mark;
  std::uint32_t generation = 0;
  void start(std::size_t triangles) {
    if (mark.size() != triangles || ++generation == 0) {
      mark.assign(triangles, 0);
      generation = 1;
    }
  }
};

struct Geometry {
  const SurfaceMesh& mesh;
  std::vector<Vec3f> centroids;
  std::vector<float> radii;  // of each triangle's bounding sphere about its centroid
};

float segment_distance2(const Vec3f& p, const Vec3f& a, const Vec3f& b) {
  const Vec3f ab = b - a;
  const float s = std::clamp(dot(p - a, ab) / std::max(dot(ab, ab), 1e-30f), 0.0f, 1.0f);
  const Vec3f d = p - (a + ab * s);
  return dot(d, d);
}

class CellBuilder {
 public:
  CellBuilder(const Geometry& g, const std::vector<SurfacePoint>& sites,
              const std::vector<Vec3f>& positions, const SpatialGrid& grid, float reach)
      : g_(g), sites_(sites), positions_(positions), grid_(grid), reach_(reach) {}

  // Cell i: its neighbour entries (one-sided), its area and normal.
  void build(std::size_t i, std::vector<Entry>& entries, float& area, Vec3f& normal,
             CellPolygon* polygon) {
    const SurfaceMesh& mesh = g_.mesh;
    const Vec3f p = positions_[i];
    const std::uint32_t t0 = sites_[i].triangle;
    normal = mesh.normal_at(t0, p);
    const Vec3f seed = std::fabs(normal[0]) < 0.6f ? vec3(1, 0, 0) : vec3(0, 1, 0);
    const Vec3f u = normalize(cross(normal, seed)), v = cross(normal, u);

    // The triangles joined to t0 through triangles within reach, and the rims among them.
    marks_.start(mesh.triangles.size());
    queue_.assign(1, t0);
    marks_.mark[t0] = marks_.generation;
    rims_.clear();
    for (std::size_t head = 0; head < queue_.size(); ++head) {
      const std::uint32_t t = queue_[head];
      for (int e = 0; e < 3; ++e) {
        if (!mesh.rim[t][static_cast<std::size_t>(e)]) continue;
        const Vec3f a = mesh.corner(t, e), b = mesh.corner(t, (e + 1) % 3);
        // A rim clips along its line only where the site faces it: past its ends the line
        // would cut off surface that goes on (around a hole's corner).
        const Vec3f ab = b - a;
        const float along = dot(p - a, ab) / std::max(dot(ab, ab), 1e-30f);
        if (along < -0.25f || along > 1.25f) continue;
        if (segment_distance2(p, a, b) < reach_ * reach_) rims_.push_back({a, b, mesh.corner(t, (e + 2) % 3)});
      }
      for (std::uint32_t corner : mesh.triangles[t]) {
        for (std::uint32_t k = mesh.vertex_offsets[corner]; k < mesh.vertex_offsets[corner + 1]; ++k) {
          const std::uint32_t w = mesh.vertex_triangles[k];
          if (marks_.mark[w] == marks_.generation) continue;
          if (length(g_.centroids[w] - p) - g_.radii[w] >= reach_) continue;
          marks_.mark[w] = marks_.generation;
          queue_.push_back(w);
        }
      }
    }

    candidates_.clear();
    grid_.for_each_near(p, reach_, [&](std::uint32_t j, float d2) {
      if (j != i && d2 > 0.0f && marks_.mark[sites_[j].triangle] == marks_.generation)
        candidates_.push_back({j, d2, 0.0f});
    });
    std::sort(candidates_.begin(), candidates_.end(), [](const Entry& a, const Entry& b) {
      return a.length != b.length ? a.length < b.length : a.j < b.j;
    });

    auto to_plane = [&](const Vec3f& d, bool& ok) {
      const float x = dot(d, u), y = dot(d, v);
      const float planar = std::sqrt(x * x + y * y), full = length(d);
      ok = planar > 0.05f * full;
      const float s = ok ? full / planar : 1.0f;
      return Vec2f{{x * s, y * s}};
    };

    const float bound = reach_;
    poly_.corners = {Vec2f{{-bound, -bound}}, Vec2f{{bound, -bound}}, Vec2f{{bound, bound}}, Vec2f{{-bound, bound}}};
    poly_.labels.assign(4, kNone);
    for (const Rim& rim : rims_) {
      bool ok_a = true, ok_b = true, ok_c = true;
      const Vec2f a = to_plane(rim.a - p, ok_a), b = to_plane(rim.b - p, ok_b);
      const Vec2f inside = to_plane(rim.inside - p, ok_c);
      const Vec2f along = b - a;
      Vec2f m{{along[1], -along[0]}};
      if (!(dot(m, m) > 0.0f)) continue;
      float c = dot(m, a);
      // Keep the side of the site, or, for a site on the rim itself, of the triangle's interior.
      const float side = std::fabs(c) > 1e-6f * std::sqrt(dot(m, m)) * reach_ ? -c : dot(inside, m) - c;
      if (side > 0.0f) m = Vec2f{{-m[0], -m[1]}}, c = -c;
      poly_.clip(m, c, kNone, next_);
      std::swap(poly_, next_);
    }
    for (const Entry& cand : candidates_) {
      bool ok = true;
      const Vec2f q = to_plane(positions_[cand.j] - p, ok);
      if (!ok) continue;
      const float q2 = dot(q, q);
      // The bisector is at |q| / 2; a polygon entirely closer cannot be clipped by it (nor by
      // any farther candidate).
      if (0.25f * q2 > poly_.radius2()) break;
      poly_.clip(q, 0.5f * q2, cand.j, next_);
      std::swap(poly_, next_);
    }

    entries.clear();
    const std::size_t count = poly_.corners.size();
    for (std::size_t k = 0; k < count; ++k) {
      const std::uint32_t j = poly_.labels[k];
      if (j == kNone) continue;
      const Vec2f d = poly_.corners[(k + 1) % count] - poly_.corners[k];
      const float l = std::sqrt(dot(d, d));
      if (l > 0.0f) entries.push_back({j, l, length(positions_[j] - p)});
    }
    area = poly_.area();
    if (polygon) *polygon = {u, v, poly_.corners};
  }

 private:
  struct Rim {
    Vec3f a, b, inside;
  };
  const Geometry& g_;
  const std::vector<SurfacePoint>& sites_;
  const std::vector<Vec3f>& positions_;
  const SpatialGrid& grid_;
  float reach_;
  Marks marks_;
  std::vector<std::uint32_t> queue_;
  std::vector<Rim> rims_;
  std::vector<Entry> candidates_;  // length holds the squared distance while sorting
  Polygon poly_, next_;
};

}  // namespace

CellGraph build_cells(const SurfaceMesh& mesh, std::vector<SurfacePoint> points,
                      const CellOptions& options, std::vector<CellPolygon>* polygons) {
  Geometry geometry{mesh, {}, {}};
  geometry.centroids.resize(mesh.triangles.size());
  geometry.radii.resize(mesh.triangles.size());
  for (std::uint32_t t = 0; t < mesh.triangles.size(); ++t) {
    const Vec3f c = (mesh.corner(t, 0) + mesh.corner(t, 1) + mesh.corner(t, 2)) * (1.0f / 3.0f);
    geometry.centroids[t] = c;
    geometry.radii[t] = std::max({length(mesh.corner(t, 0) - c), length(mesh.corner(t, 1) - c),
                                  length(mesh.corner(t, 2) - c)});
  }
  CellGraph graph;
  graph.surface_area = mesh.area;
  graph.spacing = static_cast<float>(std::sqrt(mesh.area / static_cast<double>(std::max<std::size_t>(points.size(), 1))));
  const std::size_t n = points.size();
  std::vector<Vec3f> positions(n);
  for (std::size_t i = 0; i < n; ++i) positions[i] = points[i].position;
  const float reach = kReach * repulsion_radius(mesh, n);
  const SpatialGrid grid(positions, reach);

  std::vector<std::vector<Entry>> entries(n);
  graph.areas.resize(n);
  graph.normals.resize(n);
  if (polygons) polygons->assign(options.keep_polygons ? n : 0, {});
  parallel_for_chunks(n, 256, options.threads, [&](std::size_t begin, std::size_t end) {
    CellBuilder builder(geometry, points, positions, grid, reach);
    for (std::size_t i = begin; i < end; ++i)
      builder.build(i, entries[i], graph.areas[i], graph.normals[i],
                    polygons && options.keep_polygons ? &(*polygons)[i] : nullptr);
  });

  // Symmetric neighbours: a pair's edge length and distance are the means of what its two cells
  // saw; a pair only one cell saw (rare, where the tangent planes disagree) gets half its length.
  struct Pair {
    std::uint32_t a, b;
    float length, distance;
  };
  std::vector<Pair> pairs;
  for (std::uint32_t i = 0; i < n; ++i)
    for (const Entry& e : entries[i]) pairs.push_back({std::min(i, e.j), std::max(i, e.j), e.length, e.distance});
  std::sort(pairs.begin(), pairs.end(), [](const Pair& x, const Pair& y) {
    return x.a != y.a ? x.a < y.a : x.b < y.b;
  });
  std::vector<Pair> merged;
  for (std::size_t k = 0; k < pairs.size();) {
    Pair p = pairs[k];
    if (k + 1 < pairs.size() && pairs[k + 1].a == p.a && pairs[k + 1].b == p.b) {
      p.length = 0.5f * (p.length + pairs[k + 1].length);
      p.distance = 0.5f * (p.distance + pairs[k + 1].distance);
      k += 2;
    } else {
      p.length *= 0.5f;
      k += 1;
    }
    merged.push_back(p);
  }
  graph.offsets.assign(n + 1, 0);
  for (const Pair& p : merged) ++graph.offsets[p.a + 1], ++graph.offsets[p.b + 1];
  for (std::size_t i = 0; i < n; ++i) graph.offsets[i + 1] += graph.offsets[i];
  graph.neighbours.resize(graph.offsets.back());
  graph.edge_lengths.resize(graph.offsets.back());
  graph.distances.resize(graph.offsets.back());
  std::vector<std::uint32_t> fill(graph.offsets.begin(), graph.offsets.end() - 1);
  auto put = [&](std::uint32_t from, std::uint32_t to, const Pair& p) {
    const std::uint32_t k = fill[from]++;
    graph.neighbours[k] = to;
    graph.edge_lengths[k] = p.length;
    graph.distances[k] = p.distance;
  };
  for (const Pair& p : merged) put(p.a, p.b, p), put(p.b, p.a, p);
  graph.sites = std::move(points);
  return graph;
}

}  // namespace proctex::surface
