#include "proctex/surface/walk.h"

#include <cmath>

#include "proctex/base/transform.h"

namespace proctex::surface {

SurfacePoint walk(const SurfaceMesh& mesh, SurfacePoint from, Vec3f displacement) {
  std::uint32_t t = from.triangle;
  Vec3f p = from.position;
  Vec3f n = mesh.face_normals[t];
  Vec3f v = displacement - n * dot(displacement, n);
  int entered_by = -1;  // the edge the path came in through: it cannot leave through it at once
  // A path crosses one edge per step; the bound only stops a path caught in a vertex's fan by
  // rounding, which has then already gone as far as it sensibly can.
  for (int step = 0; step < 256; ++step) {
    const Vec3f w0 = barycentric(mesh, t, p), w1 = barycentric(mesh, t, p + v);
    // The first edge the path leaves through: edge e lies opposite corner (e + 2) % 3.
    int exit = -1;
    float s_exit = 1.0f;
    for (int k = 0; k < 3; ++k) {
      const int e = (k + 1) % 3;
      if (e == entered_by || !(w1[k] < 0.0f)) continue;
      const float s = std::fmax(w0[k], 0.0f) / (std::fmax(w0[k], 0.0f) - w1[k]);
      if (s < s_exit || exit < 0) s_exit = s, exit = e;
    }
    if (exit < 0) {
      p = p + v;
      break;
    }
    const Vec3f q = p + v * s_exit;
    const std::uint32_t next = mesh.across[t][static_cast<std::size_t>(exit)];
    if (next == kNone) {
      p = q;  // a boundary: stop on it
      break;
    }
    // Unfold the rest of the path into the next triangle's plane about the shared edge.
    const Vec3f a = mesh.corner(t, exit), b = mesh.corner(t, (exit + 1) % 3);
    const Vec3f along = normalize(b - a);
    const Vec3f rest = v * (1.0f - s_exit);
    const float keep = dot(rest, along);
    const float away = length(rest - along * keep);
    // In the next triangle, "away from the edge" points towards its third corner.
    Vec3f centroid = (mesh.corner(next, 0) + mesh.corner(next, 1) + mesh.corner(next, 2)) * (1.0f / 3.0f);
    Vec3f inward = centroid - a;
    inward = normalize(inward - along * dot(inward, along));
    v = along * keep + inward * away;
    // The edge's index in the next triangle, so the path does not step straight back.
    entered_by = -1;
    const std::uint32_t va = mesh.triangles[t][static_cast<std::size_t>(exit)];
    const std::uint32_t vb = mesh.triangles[t][static_cast<std::size_t>((exit + 1) % 3)];
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t x = mesh.triangles[next][static_cast<std::size_t>(e)];
      const std::uint32_t y = mesh.triangles[next][static_cast<std::size_t>((e + 1) % 3)];
      if ((x == va && y == vb) || (x == vb && y == va)) entered_by = e;
    }
    p = q;
    t = next;
    n = mesh.face_normals[t];
  }
  return {clamp_to_triangle(mesh, t, p), t};
}

}  // namespace proctex::surface
