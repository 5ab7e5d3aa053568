#include "proctex/render/shapes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <random>
#include <sstream>

#include "proctex/base/transform.h"

namespace proctex::render {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr double kPi = 3.14159265358979323846;

Shape sphere(float radius) {
  Shape s;
  s.kind = Shape::Kind::Sphere;
  s.radius = radius;
  return s;
}
Shape torus(float major, float minor) {
  Shape s;
  s.kind = Shape::Kind::Torus;
  s.radius = major;
  s.minor_radius = minor;
  return s;
}
Shape box(float x, float y, float z) {
  Shape s;
  s.kind = Shape::Kind::Box;
  s.half_size = vec3(x, y, z);
  return s;
}
Shape cylinder(float radius, float height) {
  Shape s;
  s.kind = Shape::Kind::Cylinder;
  s.radius = radius;
  s.height = height;
  return s;
}
Shape plane(float half_side) {
  Shape s;
  s.kind = Shape::Kind::Plane;
  s.plane_size = half_side;
  return s;
}

Ray ray(Vec3f origin, Vec3f direction, float tmin = 0.0f, float tmax = kInf) {
  return Ray{origin, direction, tmin, tmax};
}

// ---- An independent reference: the shapes as implicit functions ----

struct P3 {
  double x, y, z;
};
P3 point_on(const Ray& r, double t) {
  return {r.origin[0] + t * r.direction[0], r.origin[1] + t * r.direction[1],
          r.origin[2] + t * r.direction[2]};
}

// Negative inside, zero on the surface, in units of length (the distance to the surface for the
// sphere and torus, a lower bound elsewhere).
double implicit(const Shape& s, const P3& p) {
  const double radial = std::hypot(p.x, p.z);
  switch (s.kind) {
    case Shape::Kind::Sphere: return std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z) - s.radius;
    case Shape::Kind::Torus: return std::hypot(radial - s.radius, p.y) - s.minor_radius;
    case Shape::Kind::Box:
      return std::max({std::abs(p.x) - s.half_size[0], std::abs(p.y) - s.half_size[1],
                       std::abs(p.z) - s.half_size[2]});
    case Shape::Kind::Cylinder: return std::max(radial - s.radius, std::abs(p.y) - s.height / 2);
    default: return std::nan("");
  }
}

// The implicit function's gradient, normalised: for the torus from the polynomial form
// (|p|^2 + R^2 - r^2)^2 - 4 R^2 (x^2 + z^2), not the distance the shapes code uses.
P3 unit_gradient(const Shape& s, const P3& p) {
  P3 g{0, 0, 0};
  switch (s.kind) {
    case Shape::Kind::Sphere: g = p; break;
    case Shape::Kind::Torus: {
      const double big = s.radius, small = s.minor_radius;
      const double k = 4 * (p.x * p.x + p.y * p.y + p.z * p.z + big * big - small * small);
      g = {k * p.x - 8 * big * big * p.x, k * p.y, k * p.z - 8 * big * big * p.z};
      break;
    }
    case Shape::Kind::Box: {
      const double dx = std::abs(p.x) - s.half_size[0], dy = std::abs(p.y) - s.half_size[1],
                   dz = std::abs(p.z) - s.half_size[2];
      if (dx >= dy && dx >= dz) g = {p.x > 0 ? 1.0 : -1.0, 0, 0};
      else if (dy >= dz) g = {0, p.y > 0 ? 1.0 : -1.0, 0};
      else g = {0, 0, p.z > 0 ? 1.0 : -1.0};
      break;
    }
    case Shape::Kind::Cylinder:
      if (std::hypot(p.x, p.z) - s.radius > std::abs(p.y) - s.height / 2) g = {p.x, 0, p.z};
      else g = {0, p.y > 0 ? 1.0 : -1.0, 0};
      break;
    default: break;
  }
  const double l = std::sqrt(g.x * g.x + g.y * g.y + g.z * g.z);
  return {g.x / l, g.y / l, g.z / l};
}

double shape_size(const Shape& s) {
  const Box3 b = bounds(s);
  return std::max({b.hi[0], b.hi[1], b.hi[2]});
}

// The first sign change of the implicit function along the ray within (tmin, tmax), by dense
// sampling across the (slightly enlarged) bounds and then bisection: slow and simple, a reference.
std::optional<double> reference_hit(const Shape& s, const Ray& r) {
  const Box3 b = bounds(s);
  double lo = r.tmin, hi = r.tmax;
  for (int axis = 0; axis < 3; ++axis) {
    const double margin = 0.01 * (b.hi[axis] - b.lo[axis]) + 1e-3;
    const double o = r.origin[axis], d = r.direction[axis];
    const double near = (b.lo[axis] - margin - o) / d, far = (b.hi[axis] + margin - o) / d;
    if (d == 0) {
      if (o < b.lo[axis] - margin || o > b.hi[axis] + margin) return std::nullopt;
      continue;
    }
    lo = std::max(lo, std::min(near, far));
    hi = std::min(hi, std::max(near, far));
  }
  if (!(lo < hi)) return std::nullopt;
  constexpr int kSamples = 5000;
  double a = lo, fa = implicit(s, point_on(r, lo));
  for (int i = 1; i <= kSamples; ++i) {
    const double t = lo + (hi - lo) * i / kSamples, f = implicit(s, point_on(r, t));
    if ((fa < 0) != (f < 0)) {
      double x0 = a, x1 = t;
      const bool negative_first = fa < 0;
      for (int k = 0; k < 200; ++k) {
        const double m = 0.5 * (x0 + x1);
        if ((implicit(s, point_on(r, m)) < 0) == negative_first) x0 = m;
        else x1 = m;
      }
      return 0.5 * (x0 + x1);
    }
    a = t;
    fa = f;
  }
  return std::nullopt;
}

// The checks every hit must pass: t, the point on the surface, the normal along the gradient,
// the point inside the bounds. Returns the worst of the relative errors it saw.
struct HitErrors {
  double t = 0, surface = 0, normal = 0;
  void merge(const HitErrors& o) {
    t = std::max(t, o.t);
    surface = std::max(surface, o.surface);
    normal = std::max(normal, o.normal);
  }
};

HitErrors check_hit(const Shape& s, const Ray& r, const SurfaceHit& hit, std::optional<double> expected_t) {
  HitErrors errors;
  const double size = shape_size(s);
  if (expected_t) {
    errors.t = std::abs(hit.t - *expected_t) / std::max(1.0, *expected_t);
    EXPECT_LT(errors.t, 1e-5) << "t " << hit.t << " expected " << *expected_t;
  }
  EXPECT_GT(hit.t, r.tmin);
  EXPECT_LT(hit.t, r.tmax);
  const P3 p = point_on(r, hit.t);
  errors.surface = std::abs(implicit(s, p)) / size;
  EXPECT_LT(errors.surface, 1e-4) << "hit point off the surface";
  const P3 g = unit_gradient(s, p);
  errors.normal = std::sqrt(std::pow(hit.normal[0] - g.x, 2) + std::pow(hit.normal[1] - g.y, 2) +
                            std::pow(hit.normal[2] - g.z, 2));
  EXPECT_LT(errors.normal, 1e-4) << "normal (" << hit.normal[0] << ", " << hit.normal[1] << ", "
                                 << hit.normal[2] << ") gradient (" << g.x << ", " << g.y << ", " << g.z << ")";
  EXPECT_NEAR(length(hit.normal), 1.0f, 1e-6f);
  const Box3 b = bounds(s);
  const double slack = 1e-5 * size;
  EXPECT_TRUE(p.x >= b.lo[0] - slack && p.y >= b.lo[1] - slack && p.z >= b.lo[2] - slack &&
              p.x <= b.hi[0] + slack && p.y <= b.hi[1] + slack && p.z <= b.hi[2] + slack)
      << "hit point outside bounds";
  EXPECT_GE(hit.uv[0], 0.0f);
  EXPECT_LE(hit.uv[0], 1.0f);
  EXPECT_GE(hit.uv[1], 0.0f);
  EXPECT_LE(hit.uv[1], 1.0f);
  return errors;
}

Vec3f random_unit(std::mt19937& rng) {
  std::normal_distribution<float> normal;
  for (;;) {
    const Vec3f v = vec3(normal(rng), normal(rng), normal(rng));
    if (length(v) > 1e-3f) return normalize(v);
  }
}

// Rays from `distance` towards random points of the slightly enlarged bounds (so some miss), and
// rays from random points inside the solid in random directions; every answer compared with the
// reference. Returns the worst errors.
HitErrors check_random_rays(const Shape& s, float distance, int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  const Box3 b = bounds(s);
  HitErrors worst;
  int hits = 0;
  for (int i = 0; i < count; ++i) {
    Ray r;
    if (i % 4 == 3) {  // from inside
      Vec3f origin;
      do {
        origin = vec3(unit(rng) * b.hi[0], unit(rng) * b.hi[1], unit(rng) * b.hi[2]);
      } while (implicit(s, P3{origin[0], origin[1], origin[2]}) >= 0);
      r = ray(origin, random_unit(rng) * (0.5f + 2.0f * (unit(rng) + 1.0f)));
    } else {
      const Vec3f origin = random_unit(rng) * distance;
      const Vec3f target = vec3(unit(rng) * b.hi[0], unit(rng) * b.hi[1], unit(rng) * b.hi[2]) * 1.2f;
      r = ray(origin, target - origin);
    }
    const auto hit = intersect(s, r);
    const auto expected = reference_hit(s, r);
    if (hit.has_value() != expected.has_value()) {
      ADD_FAILURE() << (hit ? "a hit the reference does not see" : "a miss the reference hits") << ": ray "
                    << i << " from (" << r.origin[0] << ", " << r.origin[1] << ", " << r.origin[2]
                    << ") along (" << r.direction[0] << ", " << r.direction[1] << ", " << r.direction[2] << ")";
      return worst;
    }
    if (hit) {
      ++hits;
      worst.merge(check_hit(s, r, *hit, expected));
    }
  }
  EXPECT_GT(hits, count / 4) << "too few hits to mean anything";
  EXPECT_LT(hits, count) << "no misses tested";
  return worst;
}

void expect_vec_near(const Vec3f& a, const Vec3f& b, float tolerance = 1e-5f) {
  EXPECT_NEAR(a[0], b[0], tolerance);
  EXPECT_NEAR(a[1], b[1], tolerance);
  EXPECT_NEAR(a[2], b[2], tolerance);
}

// ---- Sphere ----

TEST(ShapeSphere, AxisRaysHitAtTheRadiusFacingTheRay) {
  const Shape s = sphere(1.5f);
  const Vec3f axes[] = {vec3(1, 0, 0), vec3(-1, 0, 0), vec3(0, 1, 0), vec3(0, -1, 0), vec3(0, 0, 1), vec3(0, 0, -1)};
  for (const Vec3f& axis : axes) {
    const auto hit = intersect(s, ray(axis * 5.0f, axis * -1.0f));
    ASSERT_TRUE(hit);
    EXPECT_FLOAT_EQ(hit->t, 3.5f);
    expect_vec_near(hit->normal, axis);
  }
}

TEST(ShapeSphere, UvIsLongitudeAndLatitudeFromTheSouthPole) {
  const Shape s = sphere(1.0f);
  const auto equator_x = intersect(s, ray(vec3(5, 0, 0), vec3(-1, 0, 0)));
  const auto equator_z = intersect(s, ray(vec3(0, 0, 5), vec3(0, 0, -1)));
  const auto north = intersect(s, ray(vec3(0, 5, 0), vec3(0, -1, 0)));
  const auto south = intersect(s, ray(vec3(0, -5, 0), vec3(0, 1, 0)));
  ASSERT_TRUE(equator_x && equator_z && north && south);
  EXPECT_NEAR(equator_x->uv[0], 0.0f, 1e-6f);
  EXPECT_NEAR(equator_x->uv[1], 0.5f, 1e-6f);
  EXPECT_NEAR(equator_z->uv[0], 0.25f, 1e-6f);
  EXPECT_NEAR(north->uv[1], 1.0f, 1e-6f);
  EXPECT_NEAR(south->uv[1], 0.0f, 1e-6f);
}

TEST(ShapeSphere, RandomRaysAgreeWithTheReference) {
  check_random_rays(sphere(0.8f), 3.0f, 2000, 1);
  check_random_rays(sphere(0.8f), 100.0f, 1000, 2);
}

TEST(ShapeSphere, GrazingRaysHitJustInsideAndMissJustOutside) {
  const Shape s = sphere(1.0f);
  const auto inside = intersect(s, ray(vec3(-5, 1.0f - 1e-6f, 0), vec3(1, 0, 0)));
  ASSERT_TRUE(inside);
  EXPECT_NEAR(inside->t, 5.0f, 2e-3f);
  EXPECT_FALSE(intersect(s, ray(vec3(-5, 1.0f + 1e-6f, 0), vec3(1, 0, 0))));
  EXPECT_FALSE(intersect(s, ray(vec3(-100, 1.0f + 1e-5f, 0), vec3(1, 0, 0))));
}

TEST(ShapeSphere, ARayFromInsideReportsTheExitWithAnOutwardNormal) {
  const auto hit = intersect(sphere(2.0f), ray(vec3(0, 0, 0), vec3(0, 0, 1)));
  ASSERT_TRUE(hit);
  EXPECT_FLOAT_EQ(hit->t, 2.0f);
  expect_vec_near(hit->normal, vec3(0, 0, 1));
}

TEST(ShapeSphere, TminAndTmaxBoundTheHitStrictly) {
  const Shape s = sphere(1.0f);
  const Vec3f o = vec3(0, 0, -3), d = vec3(0, 0, 1);  // surface at t = 2 and t = 4
  EXPECT_FLOAT_EQ(intersect(s, ray(o, d, 3.0f))->t, 4.0f);
  EXPECT_FLOAT_EQ(intersect(s, ray(o, d, 2.0f))->t, 4.0f);
  EXPECT_FLOAT_EQ(intersect(s, ray(o, d, 0.0f, 3.0f))->t, 2.0f);
  EXPECT_FALSE(intersect(s, ray(o, d, 0.0f, 2.0f)));
  EXPECT_FALSE(intersect(s, ray(o, d, 4.0f)));
  EXPECT_FALSE(intersect(s, ray(o, d * -1.0f)));  // behind the origin
}

TEST(ShapeSphere, TIsInUnitsOfTheDirection) {
  const auto hit = intersect(sphere(1.0f), ray(vec3(0, 0, -3), vec3(0, 0, 4)));
  ASSERT_TRUE(hit);
  EXPECT_FLOAT_EQ(hit->t, 0.5f);
}

TEST(ShapeSphere, AZeroDirectionOrRadiusMisses) {
  EXPECT_FALSE(intersect(sphere(1.0f), ray(vec3(0, 0, -3), vec3(0, 0, 0))));
  EXPECT_FALSE(intersect(sphere(0.0f), ray(vec3(0, 0, -3), vec3(0, 0, 1))));
}

// ---- Torus ----

constexpr float kMajor = 1.0f, kMinor = 0.42f;

TEST(ShapeTorus, AxisParallelRaysHitTheTubeWhereExpected) {
  const Shape s = torus(kMajor, kMinor);
  // Straight down onto the top of the tube, and up onto its bottom.
  auto hit = intersect(s, ray(vec3(kMajor, 5, 0), vec3(0, -1, 0)));
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->t, 5 - kMinor, 1e-5f);
  expect_vec_near(hit->normal, vec3(0, 1, 0));
  hit = intersect(s, ray(vec3(0, -5, -kMajor), vec3(0, 1, 0)));
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->t, 5 - kMinor, 1e-5f);
  expect_vec_near(hit->normal, vec3(0, -1, 0));
  // Along x and z through the centre: the outer equator first.
  hit = intersect(s, ray(vec3(-5, 0, 0), vec3(1, 0, 0)));
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->t, 5 - kMajor - kMinor, 1e-5f);
  expect_vec_near(hit->normal, vec3(-1, 0, 0));
  hit = intersect(s, ray(vec3(0, 0, 5), vec3(0, 0, -1)));
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->t, 5 - kMajor - kMinor, 1e-5f);
  expect_vec_near(hit->normal, vec3(0, 0, 1));
  // From the centre of the hole outwards: the inner equator.
  hit = intersect(s, ray(vec3(0, 0, 0), vec3(0, 0, 1)));
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->t, kMajor - kMinor, 1e-5f);
  expect_vec_near(hit->normal, vec3(0, 0, -1));
}

TEST(ShapeTorus, RaysThroughTheHoleMiss) {
  const Shape s = torus(kMajor, kMinor);
  EXPECT_FALSE(intersect(s, ray(vec3(0, 5, 0), vec3(0, -1, 0))));
  EXPECT_FALSE(intersect(s, ray(vec3(0, -100, 0), vec3(0, 1, 0))));
  // Any segment between two points of the cylinder radial < R - r stays outside the tube.
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> angle(0.0f, 2.0f * static_cast<float>(kPi)), fraction(0.0f, 0.98f);
  const float hole = kMajor - kMinor;
  for (int i = 0; i < 2000; ++i) {
    const float a0 = angle(rng), r0 = hole * fraction(rng), a1 = angle(rng), r1 = hole * fraction(rng);
    const Vec3f top = vec3(r0 * std::cos(a0), 5.0f, r0 * std::sin(a0));
    const Vec3f bottom = vec3(r1 * std::cos(a1), -5.0f, r1 * std::sin(a1));
    EXPECT_FALSE(intersect(s, ray(top, bottom - top))) << i;
  }
}

TEST(ShapeTorus, RaysFromInsideTheTubeReportTheExit) {
  const Shape s = torus(kMajor, kMinor);
  const Vec3f centre = vec3(kMajor, 0, 0);  // on the tube's centre circle
  EXPECT_NEAR(intersect(s, ray(centre, vec3(0, 1, 0)))->t, kMinor, 1e-6f);
  EXPECT_NEAR(intersect(s, ray(centre, vec3(0, -1, 0)))->t, kMinor, 1e-6f);
  EXPECT_NEAR(intersect(s, ray(centre, vec3(1, 0, 0)))->t, kMinor, 1e-6f);
  EXPECT_NEAR(intersect(s, ray(centre, vec3(-1, 0, 0)))->t, kMinor, 1e-6f);
  // Along the tube's tangent the ray leaves through the outer wall.
  const auto along = intersect(s, ray(centre, vec3(0, 0, 1)));
  ASSERT_TRUE(along);
  EXPECT_NEAR(along->t, std::sqrt((kMajor + kMinor) * (kMajor + kMinor) - kMajor * kMajor), 1e-6f);
}

TEST(ShapeTorus, UvGoesAroundTheAxisAndAroundTheTube) {
  const Shape s = torus(kMajor, kMinor);
  const auto top = intersect(s, ray(vec3(kMajor, 5, 0), vec3(0, -1, 0)));
  const auto outer = intersect(s, ray(vec3(5, 0, 0), vec3(-1, 0, 0)));
  const auto inner = intersect(s, ray(vec3(0, 0, 0), vec3(1, 0, 0)));
  const auto quarter = intersect(s, ray(vec3(0, 0, 5), vec3(0, 0, -1)));
  ASSERT_TRUE(top && outer && inner && quarter);
  EXPECT_NEAR(top->uv[0], 0.0f, 1e-6f);
  EXPECT_NEAR(top->uv[1], 0.25f, 1e-6f);
  EXPECT_NEAR(outer->uv[1], 0.0f, 1e-6f);
  EXPECT_NEAR(inner->uv[1], 0.5f, 1e-6f);
  EXPECT_NEAR(quarter->uv[0], 0.25f, 1e-6f);
}

TEST(ShapeTorus, GrazingRaysHitJustInsideAndMissJustOutside) {
  const Shape s = torus(kMajor, kMinor);
  for (const float offset : {1e-3f, 1e-4f, 1e-5f}) {
    SCOPED_TRACE(offset);
    // Across the top of the tube, along x: the first hit is on the far side of the tube at -x.
    const float y = kMinor - offset;
    auto hit = intersect(s, ray(vec3(-5, y, 0), vec3(1, 0, 0)));
    ASSERT_TRUE(hit);
    const double half_chord = std::sqrt(double{kMinor} * kMinor - double{y} * y);
    EXPECT_NEAR(hit->t, 5 - kMajor - half_chord, 1e-5);
    EXPECT_FALSE(intersect(s, ray(vec3(-5, kMinor + offset, 0), vec3(1, 0, 0))));
    // The same from 100 units away.
    hit = intersect(s, ray(vec3(-100, y, 0), vec3(1, 0, 0)));
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->t, 100 - kMajor - half_chord, 1e-4);
    EXPECT_FALSE(intersect(s, ray(vec3(-100, kMinor + offset, 0), vec3(1, 0, 0))));
    // Along z past the outer equator.
    const float x = kMajor + kMinor - offset;
    hit = intersect(s, ray(vec3(x, 0, -5), vec3(0, 0, 1)));
    ASSERT_TRUE(hit);
    const double outer = double{kMajor} + kMinor;
    EXPECT_NEAR(hit->t, 5 - std::sqrt(outer * outer - double{x} * x), 1e-5);
    EXPECT_FALSE(intersect(s, ray(vec3(kMajor + kMinor + offset, 0, -5), vec3(0, 0, 1))));
  }
}

TEST(ShapeTorus, TheNearestFloatsAboveAndBelowTheTopOfTheTubeMissAndHit) {
  const Shape s = torus(kMajor, kMinor);
  const float below = std::nextafter(kMinor, 0.0f), above = std::nextafter(kMinor, 1.0f);
  for (const float start : {-5.0f, -100.0f}) {
    EXPECT_TRUE(intersect(s, ray(vec3(start, below, 0), vec3(1, 0, 0)))) << start;
    EXPECT_FALSE(intersect(s, ray(vec3(start, above, 0), vec3(1, 0, 0)))) << start;
    EXPECT_TRUE(intersect(s, ray(vec3(start, -below, 0.0f), vec3(1, 0, 0)))) << start;
    EXPECT_FALSE(intersect(s, ray(vec3(start, -above, 0.0f), vec3(1, 0, 0)))) << start;
  }
}

TEST(ShapeTorus, TwoRootsCloseTogetherInsideTheHoleAreBothFound) {
  // A ray along z just inside the hole's rim leaves the tube and re-enters it within a few
  // thousandths: four roots, the middle two close together.
  const Shape s = torus(kMajor, kMinor);
  const double x = kMajor - kMinor - 1e-5;
  const double inner = double{kMajor} - kMinor;
  const double gap = std::sqrt(inner * inner - x * x);  // the re-entry at z = +gap
  const Vec3f o = vec3(static_cast<float>(x), 0, -5);
  const auto first = intersect(s, ray(o, vec3(0, 0, 1)));
  ASSERT_TRUE(first);
  EXPECT_NEAR(first->t, 5 - std::sqrt((kMajor + kMinor) * (kMajor + kMinor) - x * x), 1e-5);
  const auto leaving = intersect(s, ray(o, vec3(0, 0, 1), first->t + 0.01f));
  ASSERT_TRUE(leaving);
  EXPECT_NEAR(leaving->t, 5 - gap, 1e-5);
  const auto reentering = intersect(s, ray(o, vec3(0, 0, 1), 5.0f));
  ASSERT_TRUE(reentering);
  EXPECT_NEAR(reentering->t, 5 + gap, 1e-5);
  expect_vec_near(reentering->normal, vec3(-1, 0, 0), 1e-2f);
}

TEST(ShapeTorus, RandomRaysAgreeWithTheReference) {
  HitErrors near_errors = check_random_rays(torus(kMajor, kMinor), 3.0f, 3000, 11);
  const HitErrors far_errors = check_random_rays(torus(kMajor, kMinor), 100.0f, 1500, 12);
  const HitErrors thin = check_random_rays(torus(2.0f, 0.1f), 5.0f, 1500, 13);
  const HitErrors fat = check_random_rays(torus(1.0f, 0.9f), 5.0f, 1500, 14);
  const HitErrors large = check_random_rays(torus(20.0f, 5.0f), 300.0f, 500, 15);
  const HitErrors small = check_random_rays(torus(0.01f, 0.004f), 0.05f, 500, 16);
  for (const HitErrors& e : {far_errors, thin, fat, large, small}) near_errors.merge(e);
  // Visible in --gtest_output=xml, to watch the solver's precision.
  const auto scientific = [](double x) {
    std::ostringstream text;
    text << std::scientific << std::setprecision(2) << x;
    return text.str();
  };
  RecordProperty("worst_t_error", scientific(near_errors.t));
  RecordProperty("worst_surface_error", scientific(near_errors.surface));
  RecordProperty("worst_normal_error", scientific(near_errors.normal));
}

TEST(ShapeTorus, TminTmaxAndDirectionLengthAreHonoured) {
  const Shape s = torus(kMajor, kMinor);
  const Vec3f o = vec3(-5, 0, 0), d = vec3(2, 0, 0);  // surface at x = -1.42, -0.58, 0.58, 1.42
  const float t0 = (5 - 1.42f) / 2, t1 = (5 - 0.58f) / 2, t2 = (5 + 0.58f) / 2, t3 = (5 + 1.42f) / 2;
  EXPECT_NEAR(intersect(s, ray(o, d))->t, t0, 1e-6f);
  EXPECT_NEAR(intersect(s, ray(o, d, t0 + 0.01f))->t, t1, 1e-6f);
  EXPECT_NEAR(intersect(s, ray(o, d, t1 + 0.01f))->t, t2, 1e-6f);
  EXPECT_NEAR(intersect(s, ray(o, d, t2 + 0.01f))->t, t3, 1e-6f);
  EXPECT_FALSE(intersect(s, ray(o, d, t3 + 0.01f)));
  EXPECT_FALSE(intersect(s, ray(o, d, 0.0f, t0 - 0.01f)));
}

// ---- Plane ----

TEST(ShapePlane, HitsFromEitherSideFaceUpWithUvXz) {
  const Shape s = plane(0.0f);
  auto hit = intersect(s, ray(vec3(0.5f, 2, -0.25f), vec3(0, -1, 0)));
  ASSERT_TRUE(hit);
  EXPECT_FLOAT_EQ(hit->t, 2.0f);
  expect_vec_near(hit->normal, vec3(0, 1, 0));
  EXPECT_FLOAT_EQ(hit->uv[0], 0.5f);
  EXPECT_FLOAT_EQ(hit->uv[1], -0.25f);
  hit = intersect(s, ray(vec3(3, -1, 4), vec3(1, 2, 0)));
  ASSERT_TRUE(hit);
  EXPECT_FLOAT_EQ(hit->t, 0.5f);
  expect_vec_near(hit->normal, vec3(0, 1, 0));
  EXPECT_FLOAT_EQ(hit->uv[0], 3.5f);
  EXPECT_FALSE(intersect(s, ray(vec3(0, 1, 0), vec3(1, 0, 0))));   // parallel
  EXPECT_FALSE(intersect(s, ray(vec3(0, 1, 0), vec3(0, 1, 0))));   // going away
  EXPECT_FALSE(intersect(s, ray(vec3(0, 1, 0), vec3(0, -1, 0), 0.0f, 1.0f)));
}

TEST(ShapePlane, ABoundedPlaneEndsAtItsHalfSide) {
  const Shape s = plane(2.0f);
  EXPECT_TRUE(intersect(s, ray(vec3(2.0f - 1e-5f, 1, 0), vec3(0, -1, 0))));
  EXPECT_FALSE(intersect(s, ray(vec3(2.0f + 1e-5f, 1, 0), vec3(0, -1, 0))));
  EXPECT_FALSE(intersect(s, ray(vec3(0, 1, -2.0f - 1e-5f), vec3(0, -1, 0))));
  EXPECT_FALSE(intersect(plane(-1.0f), ray(vec3(0, 1, 0), vec3(0, -1, 0))));
}

TEST(ShapePlane, AnUnboundedPlaneIsAsLargeAsItsBounds) {
  const Shape s = plane(0.0f);
  EXPECT_TRUE(intersect(s, ray(vec3(9999, 1, -9999), vec3(0, -1, 0))));
  EXPECT_FALSE(intersect(s, ray(vec3(10001, 1, 0), vec3(0, -1, 0))));
  const Box3 b = bounds(s);
  expect_vec_near(b.lo, vec3(-kUnboundedPlaneHalfSize, 0, -kUnboundedPlaneHalfSize));
  expect_vec_near(b.hi, vec3(kUnboundedPlaneHalfSize, 0, kUnboundedPlaneHalfSize));
}

TEST(ShapePlane, OtherAxesGiveWallsWithTheirOwnUvAndBounds) {
  Shape wall = plane(2.0f);
  wall.plane_axis = 2;  // z = 0, seen in (x, y)
  auto hit = intersect(wall, ray(vec3(0.5f, -0.75f, -3), vec3(0, 0, 1)));
  ASSERT_TRUE(hit);
  EXPECT_FLOAT_EQ(hit->t, 3.0f);
  expect_vec_near(hit->normal, vec3(0, 0, 1));
  EXPECT_FLOAT_EQ(hit->uv[0], 0.5f);
  EXPECT_FLOAT_EQ(hit->uv[1], -0.75f);
  EXPECT_FALSE(intersect(wall, ray(vec3(0, 2.5f, -3), vec3(0, 0, 1))));  // above its top
  EXPECT_FALSE(intersect(wall, ray(vec3(0, 1, -3), vec3(0, -1, 0))));    // parallel
  Box3 b = bounds(wall);
  expect_vec_near(b.lo, vec3(-2, -2, 0));
  expect_vec_near(b.hi, vec3(2, 2, 0));
  Shape side = plane(1.0f);
  side.plane_axis = 0;  // x = 0, seen in (z, y)
  hit = intersect(side, ray(vec3(4, 0.25f, 0.5f), vec3(-1, 0, 0)));
  ASSERT_TRUE(hit);
  expect_vec_near(hit->normal, vec3(1, 0, 0));
  EXPECT_FLOAT_EQ(hit->uv[0], 0.5f);
  EXPECT_FLOAT_EQ(hit->uv[1], 0.25f);
  b = bounds(side);
  expect_vec_near(b.lo, vec3(0, -1, -1));
}

// ---- Box ----

TEST(ShapeBox, EachFaceHasItsNormalAndPlanarUv) {
  const Shape s = box(1, 2, 3);
  const float half[3] = {1, 2, 3};
  for (int axis = 0; axis < 3; ++axis) {
    for (const float side : {-1.0f, 1.0f}) {
      Vec3f normal{};
      normal[axis] = side;
      // Aim off-centre, at 0.25 of the way along the face's other two axes.
      Vec3f target = normal * half[axis];
      for (int other = 0; other < 3; ++other)
        if (other != axis) target[other] = -0.5f * half[other];
      const auto hit = intersect(s, ray(target + normal * 10.0f, normal * -1.0f));
      ASSERT_TRUE(hit);
      EXPECT_FLOAT_EQ(hit->t, 10.0f);
      expect_vec_near(hit->normal, normal);
      EXPECT_NEAR(hit->uv[0], 0.25f, 1e-6f);
      EXPECT_NEAR(hit->uv[1], 0.25f, 1e-6f);
    }
  }
}

TEST(ShapeBox, RaysJustOutsideAFaceMissAndFromInsideLeave) {
  const Shape s = box(1, 2, 3);
  EXPECT_TRUE(intersect(s, ray(vec3(1.0f - 1e-6f, 0, -10), vec3(0, 0, 1))));
  EXPECT_FALSE(intersect(s, ray(vec3(1.0f + 1e-6f, 0, -10), vec3(0, 0, 1))));
  EXPECT_FALSE(intersect(s, ray(vec3(0, 2.0f + 1e-6f, -10), vec3(0, 0, 1))));
  const auto inside = intersect(s, ray(vec3(0.5f, 0, 0), vec3(1, 0, 0)));
  ASSERT_TRUE(inside);
  EXPECT_FLOAT_EQ(inside->t, 0.5f);
  expect_vec_near(inside->normal, vec3(1, 0, 0));
  EXPECT_FLOAT_EQ(intersect(s, ray(vec3(0, 0, -10), vec3(0, 0, 1), 8.0f))->t, 13.0f);
}

TEST(ShapeBox, RandomRaysAgreeWithTheReference) {
  check_random_rays(box(1.0f, 0.5f, 0.75f), 3.0f, 2000, 21);
  check_random_rays(box(1.0f, 0.5f, 0.75f), 100.0f, 1000, 22);
}

// ---- Cylinder ----

TEST(ShapeCylinder, SideAndCapsHitWithTheirNormalsAndUv) {
  const Shape s = cylinder(0.5f, 2.0f);
  auto side = intersect(s, ray(vec3(5, 0.5f, 0), vec3(-1, 0, 0)));
  ASSERT_TRUE(side);
  EXPECT_FLOAT_EQ(side->t, 4.5f);
  expect_vec_near(side->normal, vec3(1, 0, 0));
  EXPECT_NEAR(side->uv[0], 0.0f, 1e-6f);
  EXPECT_NEAR(side->uv[1], 0.75f, 1e-6f);
  side = intersect(s, ray(vec3(0, -1, 5), vec3(0, 0, -1)));  // on the bottom rim's height
  ASSERT_TRUE(side);
  EXPECT_NEAR(side->uv[0], 0.25f, 1e-6f);
  auto top = intersect(s, ray(vec3(0.25f, 5, 0), vec3(0, -1, 0)));
  ASSERT_TRUE(top);
  EXPECT_FLOAT_EQ(top->t, 4.0f);
  expect_vec_near(top->normal, vec3(0, 1, 0));
  EXPECT_NEAR(top->uv[0], 0.75f, 1e-6f);
  EXPECT_NEAR(top->uv[1], 0.5f, 1e-6f);
  auto bottom = intersect(s, ray(vec3(0, -5, -0.5f + 1e-6f), vec3(0, 1, 0)));  // just inside the rim
  ASSERT_TRUE(bottom);
  EXPECT_FLOAT_EQ(bottom->t, 4.0f);
  expect_vec_near(bottom->normal, vec3(0, -1, 0));
}

TEST(ShapeCylinder, RaysJustOutsideMissAndFromInsideLeave) {
  const Shape s = cylinder(0.5f, 2.0f);
  EXPECT_TRUE(intersect(s, ray(vec3(-5, 0, 0.5f - 1e-6f), vec3(1, 0, 0))));
  EXPECT_FALSE(intersect(s, ray(vec3(-5, 0, 0.5f + 1e-6f), vec3(1, 0, 0))));
  EXPECT_FALSE(intersect(s, ray(vec3(-5, 1.0f + 1e-6f, 0), vec3(1, 0, 0))));
  EXPECT_FALSE(intersect(s, ray(vec3(0.5f + 1e-6f, 5, 0), vec3(0, -1, 0))));
  EXPECT_FALSE(intersect(s, ray(vec3(0, 5, 0), vec3(0, 1, 0))));
  EXPECT_FLOAT_EQ(intersect(s, ray(vec3(0, 0, 0), vec3(0, 0, -1)))->t, 0.5f);
  EXPECT_FLOAT_EQ(intersect(s, ray(vec3(0, 0, 0), vec3(0, 1, 0)))->t, 1.0f);
}

TEST(ShapeCylinder, RandomRaysAgreeWithTheReference) {
  check_random_rays(cylinder(0.6f, 1.5f), 3.0f, 2000, 31);
  check_random_rays(cylinder(0.6f, 1.5f), 100.0f, 1000, 32);
}

// ---- Bounds and the triangulated kinds ----

TEST(ShapeBounds, AreTheTightBoxOfEachShape) {
  Box3 b = bounds(torus(1.0f, 0.25f));
  expect_vec_near(b.lo, vec3(-1.25f, -0.25f, -1.25f));
  expect_vec_near(b.hi, vec3(1.25f, 0.25f, 1.25f));
  b = bounds(cylinder(0.5f, 3.0f));
  expect_vec_near(b.hi, vec3(0.5f, 1.5f, 0.5f));
  b = bounds(box(1, 2, 3));
  expect_vec_near(b.lo, vec3(-1, -2, -3));
  b = bounds(sphere(2));
  expect_vec_near(b.hi, vec3(2, 2, 2));
  b = bounds(plane(3));
  expect_vec_near(b.lo, vec3(-3, 0, -3));
  Shape lathe;
  lathe.kind = Shape::Kind::Lathe;
  lathe.profile = {Vec2f{{0.0f, -0.5f}}, Vec2f{{0.7f, 0.0f}}, Vec2f{{0.3f, 1.5f}}};
  b = bounds(lathe);
  expect_vec_near(b.lo, vec3(-0.7f, -0.5f, -0.7f));
  expect_vec_near(b.hi, vec3(0.7f, 1.5f, 0.7f));
  Shape mesh;
  mesh.kind = Shape::Kind::Mesh;
  b = bounds(mesh);
  EXPECT_GT(b.lo[0], b.hi[0]) << "a mesh's box is empty until it is loaded";
}

TEST(ShapeTriangulatedKinds, AreNotIntersectedHere) {
  Shape lathe;
  lathe.kind = Shape::Kind::Lathe;
  lathe.profile = {Vec2f{{1.0f, 0.0f}}, Vec2f{{1.0f, 1.0f}}};
  EXPECT_FALSE(intersect(lathe, ray(vec3(5, 0.5f, 0), vec3(-1, 0, 0))));
  Shape mesh;
  mesh.kind = Shape::Kind::Mesh;
  EXPECT_FALSE(intersect(mesh, ray(vec3(5, 0, 0), vec3(-1, 0, 0))));
}

}  // namespace
}  // namespace proctex::render
