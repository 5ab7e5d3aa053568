#include "proctex/render/tessellate.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>

namespace proctex::render {
namespace {

constexpr float kPi = 3.14159265358979323846f;

// The angle of a turn's fraction u, 0 at u = 1 as at u = 0: a closed seam's two columns of
// vertices then lie at exactly the same points, which welding (surface/weld.h) joins; 2 pi in
// floats would leave a crack of 1e-7 that the geodesic distance cannot cross.
float turn(float u) { return u >= 1.0f ? 0.0f : 2.0f * kPi * u; }

// A (cols + 1) x (rows + 1) grid of vertices from a parametric surface over [0, 1]^2.
void grid(mesh::TriangleMesh& m, int cols, int rows,
          const std::function<void(float, float, Vec3f&, Vec3f&)>& surface) {
  const auto base = static_cast<std::uint32_t>(m.positions.size());
  // Reserved: growing by doubling copied the torus's 33 000 vertices into fresh pages.
  const std::size_t vertices = static_cast<std::size_t>(cols + 1) * static_cast<std::size_t>(rows + 1);
  m.positions.reserve(m.positions.size() + vertices);
  m.normals.reserve(m.normals.size() + vertices);
  m.uv.reserve(m.uv.size() + vertices);
  m.triangles.reserve(m.triangles.size() + 2 * static_cast<std::size_t>(cols) * static_cast<std::size_t>(rows));
  for (int j = 0; j <= rows; ++j) {
    for (int i = 0; i <= cols; ++i) {
      const float u = static_cast<float>(i) / static_cast<float>(cols);
      const float v = static_cast<float>(j) / static_cast<float>(rows);
      Vec3f p, n;
      surface(u, v, p, n);
      m.positions.push_back(p);
      m.normals.push_back(normalize(n));
      m.uv.push_back(Vec2f{{u, v}});
    }
  }
  const auto stride = static_cast<std::uint32_t>(cols + 1);
  for (int j = 0; j < rows; ++j) {
    for (int i = 0; i < cols; ++i) {
      const std::uint32_t a = base + static_cast<std::uint32_t>(j) * stride + static_cast<std::uint32_t>(i);
      m.triangles.push_back({a, a + stride, a + 1});
      m.triangles.push_back({a + 1, a + stride, a + stride + 1});
    }
  }
}

}  // namespace

mesh::TriangleMesh tessellate(const Shape& shape, int resolution) {
  const int n = std::max(resolution, 8);
  mesh::TriangleMesh m;
  switch (shape.kind) {
    case Shape::Kind::Sphere: {
      const float r = shape.radius;
      grid(m, n, n / 2, [r](float u, float v, Vec3f& p, Vec3f& nn) {
        const float phi = turn(u), theta = kPi * v;  // from the south pole up
        const float ring = v >= 1.0f ? 0.0f : std::sin(theta);  // the north pole exactly one point
        nn = vec3(ring * std::cos(phi), v >= 1.0f ? 1.0f : -std::cos(theta), ring * std::sin(phi));
        p = nn * r;
      });
      break;
    }
    case Shape::Kind::Torus: {
      const float big = shape.radius, small = shape.minor_radius;
      grid(m, n, std::max(8, n / 2), [big, small](float u, float v, Vec3f& p, Vec3f& nn) {
        const float a = turn(u), b = turn(v);
        const Vec3f ring = vec3(std::cos(a), 0.0f, std::sin(a));
        nn = ring * std::cos(b) + vec3(0.0f, std::sin(b), 0.0f);
        p = ring * big + nn * small;
      });
      break;
    }
    case Shape::Kind::Cylinder: {
      const float r = shape.radius, h = shape.height / 2.0f;
      grid(m, n, std::max(4, n / 4), [r, h](float u, float v, Vec3f& p, Vec3f& nn) {
        const float a = turn(u);
        nn = vec3(std::cos(a), 0.0f, std::sin(a));
        p = nn * r + vec3(0.0f, -h + 2.0f * h * v, 0.0f);
      });
      // The caps' rims at exactly the side's rim points (the bottom one turning the other way,
      // so that it faces down, through the side's columns in reverse), so that the cylinder is
      // one closed surface once welded.
      for (float side : {-1.0f, 1.0f})
        grid(m, n, 4, [r, h, side, n](float u, float v, Vec3f& p, Vec3f& nn) {
          const float column = side > 0.0f ? u : std::round((1.0f - u) * static_cast<float>(n)) / static_cast<float>(n);
          const float a = turn(column);
          nn = vec3(0.0f, side, 0.0f);
          p = vec3(std::cos(a) * r * v, side * h, std::sin(a) * r * v);
        });
      break;
    }
    case Shape::Kind::Box: {
      const Vec3f s = shape.half_size;
      for (int axis = 0; axis < 3; ++axis) {
        for (float side : {-1.0f, 1.0f}) {
          const int a = (axis + 1) % 3, b = (axis + 2) % 3;
          grid(m, n / 4, n / 4, [=](float u, float v, Vec3f& p, Vec3f& nn) {
            nn = vec3(0.0f, 0.0f, 0.0f);
            nn[axis] = side;
            p[axis] = side * s[axis];
            // Swap the grid's directions on one side so both faces wind outward.
            const float uu = side > 0.0f ? u : v, vv = side > 0.0f ? v : u;
            p[a] = (2.0f * uu - 1.0f) * s[a];
            p[b] = (2.0f * vv - 1.0f) * s[b];
          });
        }
      }
      break;
    }
    case Shape::Kind::Plane:
    default: {
      const float half = shape.plane_size > 0.0f ? shape.plane_size : 10.0f;
      // The grid's u and v along the plane's two other axes, in the order that winds its
      // triangles counter-clockwise about the normal: (x, z) about y, (y, x) about z, (z, y)
      // about x.
      const int normal = shape.plane_axis == 0 ? 0 : shape.plane_axis == 2 ? 2 : 1;
      const int a = normal == 0 ? 2 : normal == 1 ? 0 : 1;
      const int b = normal == 0 ? 1 : normal == 1 ? 2 : 0;
      grid(m, n, n, [half, normal, a, b](float u, float v, Vec3f& p, Vec3f& nn) {
        nn = Vec3f{};
        nn[normal] = 1.0f;
        p = Vec3f{};
        p[a] = (2.0f * u - 1.0f) * half;
        p[b] = (2.0f * v - 1.0f) * half;
      });
      break;
    }
  }
  return m;
}

}  // namespace proctex::render
