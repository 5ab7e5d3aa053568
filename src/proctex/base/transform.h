#pragma once
// 3D vector helpers and affine transforms (a 3x3 linear part and a translation) for the scalar
// side of rendering: object placement, cameras, normals.
#include <cmath>

#include "proctex/base/vec.h"

namespace proctex {

inline Vec3f vec3(float x, float y, float z) { return Vec3f{{x, y, z}}; }
inline Vec3f cross(const Vec3f& a, const Vec3f& b) {
  return vec3(a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]);
}
// a / |a|; the zero vector stays zero.
inline Vec3f normalize(const Vec3f& a) {
  const float l = length(a);
  return l > 0.0f ? a * (1.0f / l) : a;
}
inline Vec3f mul(const Vec3f& a, const Vec3f& b) { return vec3(a[0] * b[0], a[1] * b[1], a[2] * b[2]); }

// p' = M p + t. Row-major M.
struct Affine {
  float m[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  Vec3f t{};

  static Affine translate(const Vec3f& d) {
    Affine a;
    a.t = d;
    return a;
  }
  static Affine scale(const Vec3f& s) {
    Affine a;
    for (int i = 0; i < 3; ++i) a.m[i][i] = s[i];
    return a;
  }
  // Rotation by `degrees` about unit axis (right-handed).
  static Affine rotate(const Vec3f& axis, float degrees) {
    const Vec3f u = normalize(axis);
    const float r = degrees * 3.14159265358979323846f / 180.0f, c = std::cos(r), s = std::sin(r);
    const float k = 1.0f - c;
    Affine a;
    a.m[0][0] = c + u[0] * u[0] * k;
    a.m[0][1] = u[0] * u[1] * k - u[2] * s;
    a.m[0][2] = u[0] * u[2] * k + u[1] * s;
    a.m[1][0] = u[1] * u[0] * k + u[2] * s;
    a.m[1][1] = c + u[1] * u[1] * k;
    a.m[1][2] = u[1] * u[2] * k - u[0] * s;
    a.m[2][0] = u[2] * u[0] * k - u[1] * s;
    a.m[2][1] = u[2] * u[1] * k + u[0] * s;
    a.m[2][2] = c + u[2] * u[2] * k;
    return a;
  }

  Vec3f vector(const Vec3f& v) const {
    return vec3(m[0][0] * v[0] + m[0][1] * v[1] + m[0][2] * v[2],
                m[1][0] * v[0] + m[1][1] * v[1] + m[1][2] * v[2],
                m[2][0] * v[0] + m[2][1] * v[1] + m[2][2] * v[2]);
  }
  Vec3f point(const Vec3f& p) const { return vector(p) + t; }

  // this after other: (this * other) p = this(other(p)).
  Affine operator*(const Affine& o) const {
    Affine r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        r.m[i][j] = m[i][0] * o.m[0][j] + m[i][1] * o.m[1][j] + m[i][2] * o.m[2][j];
    r.t = vector(o.t) + t;
    return r;
  }

  bool is_identity() const {
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        if (m[i][j] != (i == j ? 1.0f : 0.0f)) return false;
    return t[0] == 0.0f && t[1] == 0.0f && t[2] == 0.0f;
  }

  float determinant() const {
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
           m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  }
  // The inverse; the transform must not be singular.
  Affine inverse() const {
    const float d = 1.0f / determinant();
    Affine r;
    r.m[0][0] = (m[1][1] * m[2][2] - m[1][2] * m[2][1]) * d;
    r.m[0][1] = (m[0][2] * m[2][1] - m[0][1] * m[2][2]) * d;
    r.m[0][2] = (m[0][1] * m[1][2] - m[0][2] * m[1][1]) * d;
    r.m[1][0] = (m[1][2] * m[2][0] - m[1][0] * m[2][2]) * d;
    r.m[1][1] = (m[0][0] * m[2][2] - m[0][2] * m[2][0]) * d;
    r.m[1][2] = (m[0][2] * m[1][0] - m[0][0] * m[1][2]) * d;
    r.m[2][0] = (m[1][0] * m[2][1] - m[1][1] * m[2][0]) * d;
    r.m[2][1] = (m[0][1] * m[2][0] - m[0][0] * m[2][1]) * d;
    r.m[2][2] = (m[0][0] * m[1][1] - m[0][1] * m[1][0]) * d;
    r.t = r.vector(t) * -1.0f;
    return r;
  }
  // Normals transform by the inverse transpose of the linear part.
  Vec3f normal(const Vec3f& n) const {
    const Affine inv = inverse();
    return normalize(vec3(inv.m[0][0] * n[0] + inv.m[1][0] * n[1] + inv.m[2][0] * n[2],
                          inv.m[0][1] * n[0] + inv.m[1][1] * n[1] + inv.m[2][1] * n[2],
                          inv.m[0][2] * n[0] + inv.m[1][2] * n[1] + inv.m[2][2] * n[2]));
  }
};

}  // namespace proctex
