#include "proctex/render/shapes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace proctex::render {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kInf = std::numeric_limits<double>::infinity();

// ---- Double-precision vectors and the ray in unit-direction form ----

struct Dvec3 {
  std::array<double, 3> v{};
  double& operator[](int i) { return v[i]; }
  double operator[](int i) const { return v[i]; }
  double x() const { return v[0]; }
  double y() const { return v[1]; }
  double z() const { return v[2]; }
};
Dvec3 dvec3(double x, double y, double z) { return Dvec3{{x, y, z}}; }
Dvec3 to_double(const Vec3f& a) { return dvec3(a[0], a[1], a[2]); }
Dvec3 operator+(const Dvec3& a, const Dvec3& b) { return dvec3(a[0] + b[0], a[1] + b[1], a[2] + b[2]); }
Dvec3 operator-(const Dvec3& a, const Dvec3& b) { return dvec3(a[0] - b[0], a[1] - b[1], a[2] - b[2]); }
Dvec3 operator*(const Dvec3& a, double s) { return dvec3(a[0] * s, a[1] * s, a[2] * s); }
double dot(const Dvec3& a, const Dvec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3f to_float_unit(const Dvec3& a) {
  const double l = std::sqrt(dot(a, a));
  const Dvec3 n = l > 0 ? a * (1.0 / l) : a;
  return vec3(static_cast<float>(n[0]), static_cast<float>(n[1]), static_cast<float>(n[2]));
}

// An angle from atan2 as a fraction of a turn in [0, 1].
double turn_fraction(double angle) {
  const double f = angle / (2.0 * kPi);
  return f < 0.0 ? f + 1.0 : f;
}

double clamp01(double x) { return std::clamp(x, 0.0, 1.0); }

Vec2f uv_of(double u, double v) { return Vec2f{{static_cast<float>(u), static_cast<float>(v)}}; }

// The ray with its direction normalised, in double: s is the distance along it, t = s / length.
// Solving in distance keeps the polynomial coefficients of the same magnitude whatever the
// caller's direction length.
struct UnitRay {
  Dvec3 origin, direction;
  double length = 1.0;
  double smin = 0.0, smax = kInf;
  float tmin = 0.0f, tmax = 0.0f;

  Dvec3 at(double s) const { return origin + direction * s; }
  // The caller's t for distance s when it lies strictly inside (tmin, tmax) after rounding to
  // float, so that the reported t itself honours the interval.
  std::optional<float> accept(double s) const {
    if (!std::isfinite(s)) return std::nullopt;
    const float t = static_cast<float>(s / length);
    if (t > tmin && t < tmax) return t;
    return std::nullopt;
  }
};

std::optional<UnitRay> unit_ray(const Ray& ray) {
  UnitRay unit;
  unit.origin = to_double(ray.origin);
  const Dvec3 d = to_double(ray.direction);
  unit.length = std::sqrt(dot(d, d));
  if (!(unit.length > 0.0) || !std::isfinite(unit.length)) return std::nullopt;
  unit.direction = d * (1.0 / unit.length);
  unit.tmin = ray.tmin;
  unit.tmax = ray.tmax;
  unit.smin = static_cast<double>(ray.tmin) * unit.length;
  unit.smax = static_cast<double>(ray.tmax) * unit.length;
  return unit;
}

// ---- Convex solids: the interval of the ray inside, with the faces where it enters and leaves ----

struct Span {
  double enter, exit;
  int enter_face, exit_face;  // shape-specific face numbers
};

// The first of enter and exit that lies in the ray's interval: a ray from outside reports where
// it enters, a ray from inside where it leaves. surface(point, face, t) builds the hit.
template <class Surface>
std::optional<SurfaceHit> first_crossing(const UnitRay& ray, const Span& span, Surface surface) {
  if (const auto t = ray.accept(span.enter)) return surface(ray.at(span.enter), span.enter_face, *t);
  if (const auto t = ray.accept(span.exit)) return surface(ray.at(span.exit), span.exit_face, *t);
  return std::nullopt;
}

// The slab method. Face numbers: 2 * axis + (1 on the positive side, 0 on the negative one).
std::optional<Span> box_span(const UnitRay& ray, const Dvec3& half) {
  Span span{-kInf, kInf, -1, -1};
  for (int axis = 0; axis < 3; ++axis) {
    const double o = ray.origin[axis], d = ray.direction[axis], h = half[axis];
    if (d == 0.0) {
      // Parallel to this slab: inside it everywhere or nowhere (and no 0 * inf below).
      if (std::abs(o) > h) return std::nullopt;
      continue;
    }
    const bool forward = d > 0.0;
    const double near = ((forward ? -h : h) - o) / d, far = ((forward ? h : -h) - o) / d;
    if (near > span.enter) {
      span.enter = near;
      span.enter_face = 2 * axis + (forward ? 0 : 1);
    }
    if (far < span.exit) {
      span.exit = far;
      span.exit_face = 2 * axis + (forward ? 1 : 0);
    }
  }
  if (span.enter > span.exit) return std::nullopt;
  return span;
}

std::optional<SurfaceHit> intersect_box(const Vec3f& half_size, const UnitRay& ray) {
  const Dvec3 half = to_double(half_size);
  if (!(half[0] > 0 && half[1] > 0 && half[2] > 0)) return std::nullopt;
  const auto span = box_span(ray, half);
  if (!span) return std::nullopt;
  return first_crossing(ray, *span, [&](const Dvec3& p, int face, float t) {
    const int axis = face / 2;
    Vec3f normal{};
    normal[axis] = face % 2 == 1 ? 1.0f : -1.0f;
    // The face's two other axes, in the order the header documents.
    static constexpr int kU[3] = {2, 0, 0}, kV[3] = {1, 2, 1};
    const int a = kU[axis], b = kV[axis];
    return SurfaceHit{t, normal,
                      uv_of(clamp01((p[a] + half[a]) / (2 * half[a])),
                            clamp01((p[b] + half[b]) / (2 * half[b])))};
  });
}

std::optional<SurfaceHit> intersect_sphere(double radius, const UnitRay& ray) {
  if (!(radius > 0)) return std::nullopt;
  // Distances from the foot of the perpendicular from the centre: no cancellation between
  // |origin|^2 and radius^2 for far origins.
  const double foot = -dot(ray.origin, ray.direction);
  const Dvec3 closest = ray.at(foot);
  const double half_chord2 = radius * radius - dot(closest, closest);
  if (half_chord2 < 0) return std::nullopt;
  const double half_chord = std::sqrt(half_chord2);
  const Span span{foot - half_chord, foot + half_chord, 0, 0};
  return first_crossing(ray, span, [&](const Dvec3& p, int, float t) {
    const double r = std::sqrt(dot(p, p));
    return SurfaceHit{t, to_float_unit(p),
                      uv_of(turn_fraction(std::atan2(p.z(), p.x())),
                            std::acos(std::clamp(-p.y() / r, -1.0, 1.0)) / kPi)};
  });
}

std::optional<SurfaceHit> intersect_cylinder(double radius, double height, const UnitRay& ray) {
  if (!(radius > 0 && height > 0)) return std::nullopt;
  constexpr int kSide = 0, kBottom = 1, kTop = 2;
  const double half_height = height / 2;
  const Dvec3& o = ray.origin;
  const Dvec3& d = ray.direction;
  // Inside the infinite cylinder, measured from the point of closest approach to the axis.
  Span span{-kInf, kInf, kSide, kSide};
  const double radial2 = d.x() * d.x() + d.z() * d.z();
  if (radial2 == 0.0) {
    if (o.x() * o.x() + o.z() * o.z() > radius * radius) return std::nullopt;
  } else {
    const double foot = -(o.x() * d.x() + o.z() * d.z()) / radial2;
    const double cx = o.x() + foot * d.x(), cz = o.z() + foot * d.z();
    const double half_chord2 = (radius * radius - (cx * cx + cz * cz)) / radial2;
    if (half_chord2 < 0) return std::nullopt;
    const double half_chord = std::sqrt(half_chord2);
    span.enter = foot - half_chord;
    span.exit = foot + half_chord;
  }
  // Inside the slab between the caps.
  if (d.y() == 0.0) {
    if (std::abs(o.y()) > half_height) return std::nullopt;
  } else {
    const bool up = d.y() > 0;
    const double near = ((up ? -half_height : half_height) - o.y()) / d.y();
    const double far = ((up ? half_height : -half_height) - o.y()) / d.y();
    if (near > span.enter) {
      span.enter = near;
      span.enter_face = up ? kBottom : kTop;
    }
    if (far < span.exit) {
      span.exit = far;
      span.exit_face = up ? kTop : kBottom;
    }
  }
  if (span.enter > span.exit) return std::nullopt;
  return first_crossing(ray, span, [&](const Dvec3& p, int face, float t) {
    if (face == kSide) {
      return SurfaceHit{t, to_float_unit(dvec3(p.x(), 0.0, p.z())),
                        uv_of(turn_fraction(std::atan2(p.z(), p.x())),
                              clamp01((p.y() + half_height) / height))};
    }
    return SurfaceHit{t, vec3(0.0f, face == kTop ? 1.0f : -1.0f, 0.0f),
                      uv_of(clamp01(p.x() / (2 * radius) + 0.5), clamp01(p.z() / (2 * radius) + 0.5))};
  });
}

// The plane through the origin normal to `axis`, seen in the (u, v) axes of shapes.h's table.
struct PlaneAxes {
  int normal, u, v;
};
PlaneAxes plane_axes(int axis) {
  if (axis == 0) return {0, 2, 1};
  if (axis == 2) return {2, 0, 1};
  return {1, 0, 2};
}

std::optional<SurfaceHit> intersect_plane(double plane_size, int axis, const UnitRay& ray) {
  if (plane_size < 0) return std::nullopt;
  const PlaneAxes a = plane_axes(axis);
  const double half = plane_size > 0 ? plane_size : kUnboundedPlaneHalfSize;
  if (ray.direction[a.normal] == 0.0) return std::nullopt;
  const double s = -ray.origin[a.normal] / ray.direction[a.normal];
  const auto t = ray.accept(s);
  if (!t) return std::nullopt;
  const Dvec3 p = ray.at(s);
  if (std::abs(p[a.u]) > half || std::abs(p[a.v]) > half) return std::nullopt;
  Vec3f normal{};
  normal[a.normal] = 1.0f;
  return SurfaceHit{*t, normal, uv_of(p[a.u], p[a.v])};
}

// ---- Real roots of a polynomial of degree <= 4 by isolation ----
//
// The interval is cut at the roots of the derivative (found the same way, recursively), so the
// polynomial is monotonic on each piece and has a root there exactly when the ends differ in
// sign; each such root is polished by Newton's method kept inside its bracket. Unlike a closed
// form (Ferrari), nothing is lost to cancellation among the cubic resolvent's terms, and a
// grazing ray, whose two roots nearly coincide, still shows as a sign change at the derivative's
// root between them.

template <int Degree>
struct Polynomial {
  std::array<double, Degree + 1> c{};  // c[i] multiplies x^i

  double operator()(double x) const {
    double value = c[Degree];
    for (int i = Degree - 1; i >= 0; --i) value = value * x + c[i];
    return value;
  }
  Polynomial<Degree - 1> derivative() const {
    Polynomial<Degree - 1> d;
    for (int i = 1; i <= Degree; ++i) d.c[i - 1] = i * c[i];
    return d;
  }
};

// The root in [a, b] of p, monotonic there, where p(a) = fa and p(b) differ in sign.
template <int Degree>
double polish_root(const Polynomial<Degree>& p, const Polynomial<Degree - 1>& slope, double a, double b,
                   double fa, double tolerance) {
  const bool negative_at_a = fa < 0;
  double x = 0.5 * (a + b);
  for (int iteration = 0; iteration < 100; ++iteration) {
    const double fx = p(x);
    if (fx == 0.0) return x;
    if ((fx < 0) == negative_at_a) a = x;
    else b = x;
    const double dfx = slope(x);
    double next = dfx != 0.0 ? x - fx / dfx : a;
    if (!(next > a && next < b)) next = 0.5 * (a + b);  // Newton left the bracket: bisect
    if (std::abs(next - x) <= tolerance) return next;
    x = next;
  }
  return x;
}

// Calls found(root) for the roots of p in (lo, hi], in increasing order, until it returns true;
// returns whether it did. A root exactly at lo is skipped: it ends the previous piece, or lies
// outside the ray. The derivative's roots are visited the same way, lazily, so the search stops
// at the first root the caller accepts.
template <int Degree, class Found>
bool visit_roots(const Polynomial<Degree>& p, double lo, double hi, double tolerance, Found&& found) {
  if constexpr (Degree == 1) {
    if (p.c[1] == 0.0) return false;
    const double root = -p.c[0] / p.c[1];
    return root > lo && root <= hi && found(root);
  } else {
    const Polynomial<Degree - 1> slope = p.derivative();
    double a = lo, fa = p(lo);
    // The piece from a to b, a root of the slope (or hi), on which p is monotonic.
    const auto piece = [&](double b) {
      if (!(b > a)) return false;
      const double fb = p(b);
      const bool crosses = fb == 0.0 || (fa != 0.0 && (fa < 0) != (fb < 0));
      const bool done = crosses && found(fb == 0.0 ? b : polish_root(p, slope, a, b, fa, tolerance));
      a = b;
      fa = fb;
      return done;
    };
    return visit_roots(slope, lo, hi, tolerance, piece) || piece(hi);
  }
}

// ---- Torus ----

std::optional<SurfaceHit> intersect_torus(double major, double minor, const UnitRay& ray) {
  if (!(major > 0 && minor > 0)) return std::nullopt;
  // Only the part of the ray inside the (slightly enlarged) bounding box is searched: it keeps
  // the quartic well scaled for far origins, and the margin keeps a root that lies on the box
  // itself (a ray entering at the top of the tube) away from the end of the search interval.
  const double margin = 1e-3 * (major + minor);
  const auto box = box_span(ray, dvec3(major + minor + margin, minor + margin, major + minor + margin));
  if (!box) return std::nullopt;
  const double lo = std::max(box->enter, ray.smin), hi = std::min(box->exit, ray.smax);
  if (!(lo < hi)) return std::nullopt;

  // With the origin moved to the middle of that interval, p(u) = o + u d and |d| = 1:
  //   F(p) = (|p|^2 + R^2 - r^2)^2 - 4 R^2 (p_x^2 + p_z^2),
  // negative inside the tube, as a quartic in u.
  const double mid = 0.5 * (lo + hi);
  const Dvec3 o = ray.at(mid);
  const Dvec3& d = ray.direction;
  const double r2 = major * major, four_r2 = 4.0 * r2;
  const double b = dot(o, d);
  const double g = dot(o, o) + r2 - minor * minor;
  const double radial_dd = d.x() * d.x() + d.z() * d.z();
  const double radial_od = o.x() * d.x() + o.z() * d.z();
  const double radial_oo = o.x() * o.x() + o.z() * o.z();
  Polynomial<4> quartic;
  quartic.c = {g * g - four_r2 * radial_oo, 4.0 * b * g - 2.0 * four_r2 * radial_od,
               4.0 * b * b + 2.0 * g - four_r2 * radial_dd, 4.0 * b, 1.0};

  const double tolerance = 1e-15 * (hi - lo);
  std::optional<float> t;
  double s = 0;
  visit_roots(quartic, lo - mid, hi - mid, tolerance, [&](double u) {
    s = mid + u;
    t = ray.accept(s);
    return t.has_value();
  });
  if (!t) return std::nullopt;

  const Dvec3 p = ray.at(s);
  const double radial = std::sqrt(p.x() * p.x() + p.z() * p.z());
  // The normal points from the nearest point of the tube's centre circle.
  const Dvec3 centre = radial > 0 ? dvec3(p.x(), 0.0, p.z()) * (major / radial) : dvec3(0, 0, 0);
  return SurfaceHit{*t, to_float_unit(p - centre),
                    uv_of(turn_fraction(std::atan2(p.z(), p.x())),
                          turn_fraction(std::atan2(p.y(), radial - major)))};
}

Box3 symmetric_box(float x, float y, float z) { return Box3{vec3(-x, -y, -z), vec3(x, y, z)}; }

}  // namespace

std::optional<SurfaceHit> intersect(const Shape& shape, const Ray& ray) {
  const auto unit = unit_ray(ray);
  if (!unit) return std::nullopt;
  switch (shape.kind) {
    case Shape::Kind::Sphere: return intersect_sphere(shape.radius, *unit);
    case Shape::Kind::Torus: return intersect_torus(shape.radius, shape.minor_radius, *unit);
    case Shape::Kind::Plane: return intersect_plane(shape.plane_size, shape.plane_axis, *unit);
    case Shape::Kind::Box: return intersect_box(shape.half_size, *unit);
    case Shape::Kind::Cylinder: return intersect_cylinder(shape.radius, shape.height, *unit);
    case Shape::Kind::Lathe:
    case Shape::Kind::Mesh: return std::nullopt;
  }
  return std::nullopt;
}

Box3 bounds(const Shape& shape) {
  switch (shape.kind) {
    case Shape::Kind::Sphere: return symmetric_box(shape.radius, shape.radius, shape.radius);
    case Shape::Kind::Torus: {
      const float outer = shape.radius + shape.minor_radius;
      return symmetric_box(outer, shape.minor_radius, outer);
    }
    case Shape::Kind::Plane: {
      const float half = shape.plane_size > 0 ? shape.plane_size : kUnboundedPlaneHalfSize;
      Vec3f extent = vec3(half, half, half);
      extent[plane_axes(shape.plane_axis).normal] = 0.0f;
      return symmetric_box(extent[0], extent[1], extent[2]);
    }
    case Shape::Kind::Box: return symmetric_box(shape.half_size[0], shape.half_size[1], shape.half_size[2]);
    case Shape::Kind::Cylinder: return symmetric_box(shape.radius, shape.height / 2, shape.radius);
    case Shape::Kind::Lathe: {
      if (shape.profile.empty()) break;
      float radius = 0.0f, y_lo = shape.profile[0][1], y_hi = shape.profile[0][1];
      for (const Vec2f& point : shape.profile) {
        radius = std::max(radius, std::abs(point[0]));
        y_lo = std::min(y_lo, point[1]);
        y_hi = std::max(y_hi, point[1]);
      }
      return Box3{vec3(-radius, y_lo, -radius), vec3(radius, y_hi, radius)};
    }
    case Shape::Kind::Mesh: break;
  }
  constexpr float kInfF = std::numeric_limits<float>::infinity();
  return Box3{vec3(kInfF, kInfF, kInfF), vec3(-kInfF, -kInfF, -kInfF)};
}

}  // namespace proctex::render
