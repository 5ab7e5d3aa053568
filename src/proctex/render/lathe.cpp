#include "proctex/render/lathe.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>

#include "proctex/base/error.h"
#include "proctex/base/transform.h"

namespace proctex::render {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Profile points in double: tangents and arc lengths are sums of many small differences.
struct Point2 {
  double r, y;
};
Point2 to_point(const Vec2f& p) { return {p[0], p[1]}; }
Point2 operator-(Point2 a, Point2 b) { return {a.r - b.r, a.y - b.y}; }
Point2 operator+(Point2 a, Point2 b) { return {a.r + b.r, a.y + b.y}; }
Point2 operator*(Point2 a, double s) { return {a.r * s, a.y * s}; }
double length(Point2 a) { return std::hypot(a.r, a.y); }
Point2 unit(Point2 a) {
  const double l = length(a);
  return l > 0 ? a * (1.0 / l) : a;
}

std::string describe(const Vec2f& p) {
  std::ostringstream text;
  text << "(" << p[0] << ", " << p[1] << ")";
  return text.str();
}

[[noreturn]] void reject(const std::string& problem) { throw UserError("lathe profile: " + problem); }

// The outward normal, in the (radius, y) plane, of the surface at profile point i.
Point2 profile_normal(const std::vector<Point2>& points, std::size_t i) {
  Point2 tangent{0, 0};
  if (i > 0) tangent = tangent + unit(points[i] - points[i - 1]);
  if (i + 1 < points.size()) tangent = tangent + unit(points[i + 1] - points[i]);
  // A profile that doubles back on itself at i: its incoming direction is the better guess.
  if (length(tangent) == 0) tangent = points[i] - points[i - 1];
  Point2 normal = unit(Point2{tangent.y, -tangent.r});  // the tangent turned clockwise
  // A smooth surface meets the axis at right angles, whatever the last segment's slope.
  const bool end = i == 0 || i + 1 == points.size();
  if (end && points[i].r == 0 && normal.y != 0) normal = Point2{0, normal.y > 0 ? 1.0 : -1.0};
  return normal;
}

// A point on the centripetal Catmull-Rom segment from p1 to p2 (alpha = 1/2, which neither
// overshoots into cusps nor loops: Yuksel, Schaefer and Keyser 2011), at fraction s, by Barry and
// Goldman's pyramid of linear interpolations over knots spaced by sqrt(distance).
Point2 catmull_rom(Point2 p0, Point2 p1, Point2 p2, Point2 p3, double s) {
  const double t0 = 0, t1 = t0 + std::sqrt(length(p1 - p0)), t2 = t1 + std::sqrt(length(p2 - p1)),
               t3 = t2 + std::sqrt(length(p3 - p2));
  const double t = t1 + s * (t2 - t1);
  const auto lerp = [t](Point2 a, Point2 b, double ta, double tb) {
    return a * ((tb - t) / (tb - ta)) + b * ((t - ta) / (tb - ta));
  };
  const Point2 a1 = lerp(p0, p1, t0, t1), a2 = lerp(p1, p2, t1, t2), a3 = lerp(p2, p3, t2, t3);
  const Point2 b1 = lerp(a1, a2, t0, t2), b2 = lerp(a2, a3, t1, t3);
  return lerp(b1, b2, t1, t2);
}

}  // namespace

void validate_lathe_profile(const std::vector<Vec2f>& profile) {
  if (profile.size() < 2)
    reject("needs at least 2 points, got " + std::to_string(profile.size()));
  for (std::size_t i = 0; i < profile.size(); ++i) {
    const Vec2f& p = profile[i];
    const std::string name = "point " + std::to_string(i + 1);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1])) reject(name + " is not finite: " + describe(p));
    if (p[0] < 0) {
      std::ostringstream radius;
      radius << p[0];
      reject(name + " has a negative radius " + radius.str());
    }
    if (i > 0 && p == profile[i - 1])
      reject("points " + std::to_string(i) + " and " + std::to_string(i + 1) + " are the same, " +
             describe(p));
  }
}

mesh::TriangleMesh lathe_mesh(const std::vector<Vec2f>& profile, int segments) {
  validate_lathe_profile(profile);
  if (segments < 3)
    throw UserError("lathe: needs at least 3 segments around the axis, got " + std::to_string(segments));
  if (static_cast<double>(profile.size()) * (static_cast<double>(segments) + 1) > 1e8)
    throw UserError("lathe: " + std::to_string(profile.size()) + " profile points times " +
                    std::to_string(segments) + " segments is too many vertices (over 100 million)");

  std::vector<Point2> points;
  points.reserve(profile.size());
  for (const Vec2f& p : profile) points.push_back(to_point(p));
  std::vector<double> arc_length(points.size(), 0.0);
  for (std::size_t i = 1; i < points.size(); ++i)
    arc_length[i] = arc_length[i - 1] + length(points[i] - points[i - 1]);
  const double total_length = arc_length.back();

  const std::size_t columns = static_cast<std::size_t>(segments) + 1;
  std::vector<double> cosines(columns), sines(columns);
  for (std::size_t j = 0; j < columns; ++j) {
    const double angle = 2.0 * kPi * static_cast<double>(j) / segments;
    cosines[j] = std::cos(angle);
    sines[j] = std::sin(angle);
  }
  // The seam column repeats the first exactly: cos(2pi) rounds to 1 but sin(2pi) does not to 0.
  cosines.back() = 1.0;
  sines.back() = 0.0;

  mesh::TriangleMesh mesh;
  mesh.positions.reserve(points.size() * columns);
  mesh.normals.reserve(points.size() * columns);
  mesh.uv.reserve(points.size() * columns);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Point2 p = points[i], n = profile_normal(points, i);
    const float v = static_cast<float>(arc_length[i] / total_length);
    for (std::size_t j = 0; j < columns; ++j) {
      mesh.positions.push_back(vec3(static_cast<float>(p.r * cosines[j]), static_cast<float>(p.y),
                                    static_cast<float>(p.r * sines[j])));
      mesh.normals.push_back(normalize(vec3(static_cast<float>(n.r * cosines[j]), static_cast<float>(n.y),
                                            static_cast<float>(n.r * sines[j]))));
      mesh.uv.push_back(Vec2f{{static_cast<float>(j) / static_cast<float>(segments), v}});
    }
  }

  mesh.triangles.reserve((points.size() - 1) * static_cast<std::size_t>(segments) * 2);
  const auto vertex = [columns](std::size_t i, std::size_t j) {
    return static_cast<std::uint32_t>(i * columns + j);
  };
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    for (std::size_t j = 0; j + 1 < columns; ++j) {
      // Going up the profile and round in +angle, (i, j) -> (i + 1, j) -> (i + 1, j + 1) turns
      // counter-clockwise seen from the right of the profile, where the normals point.
      mesh.triangles.push_back({vertex(i, j), vertex(i + 1, j), vertex(i + 1, j + 1)});
      mesh.triangles.push_back({vertex(i, j), vertex(i + 1, j + 1), vertex(i, j + 1)});
    }
  }
  return mesh;
}

std::vector<Vec2f> vase_profile() {
  // (radius, y), counter-clockwise round the wall's cross-section so the normals face out.
  static constexpr std::array<Point2, 30> kControl = {{
      {0.000, 0.000}, {0.160, 0.000}, {0.235, 0.006}, {0.262, 0.030},  // base and foot
      {0.285, 0.090}, {0.345, 0.200}, {0.385, 0.320}, {0.380, 0.440},  // belly
      {0.320, 0.580}, {0.225, 0.700}, {0.160, 0.790}, {0.140, 0.870},  // shoulder and neck
      {0.155, 0.940}, {0.195, 0.995}, {0.215, 1.020}, {0.205, 1.038},  // lip, rolling over
      {0.185, 1.036}, {0.165, 1.012}, {0.132, 0.950}, {0.118, 0.870},  // inside the lip, neck
      {0.137, 0.785}, {0.200, 0.695}, {0.295, 0.580}, {0.352, 0.440},  // inside wall
      {0.357, 0.320}, {0.320, 0.200}, {0.262, 0.110}, {0.190, 0.066},
      {0.100, 0.056}, {0.000, 0.055},  // inner floor, back to the axis
  }};
  constexpr int kSamplesPerSpan = 8;
  const std::size_t n = kControl.size();
  // Phantom ends continue the first and last spans straight on.
  const auto control = [&](std::ptrdiff_t k) {
    if (k < 0) return kControl[0] * 2.0 - kControl[1];
    if (k >= static_cast<std::ptrdiff_t>(n)) return kControl[n - 1] * 2.0 - kControl[n - 2];
    return kControl[static_cast<std::size_t>(k)];
  };
  std::vector<Vec2f> profile;
  for (std::ptrdiff_t k = 0; k + 1 < static_cast<std::ptrdiff_t>(n); ++k) {
    for (int sample = 0; sample < kSamplesPerSpan; ++sample) {
      const Point2 p = catmull_rom(control(k - 1), control(k), control(k + 1), control(k + 2),
                                   static_cast<double>(sample) / kSamplesPerSpan);
      // The spline dips a hair below the flat base between its first points; the vase stands on
      // y = 0, so clamp it there.
      profile.push_back(Vec2f{{static_cast<float>(std::max(p.r, 0.0)), static_cast<float>(std::max(p.y, 0.0))}});
    }
  }
  profile.push_back(Vec2f{{static_cast<float>(kControl[n - 1].r), static_cast<float>(kControl[n - 1].y)}});
  return profile;
}

std::vector<surface::Curvature> lathe_curvature(const std::vector<Vec2f>& profile, int segments) {
  validate_lathe_profile(profile);
  std::vector<Point2> points;
  for (const Vec2f& p : profile) points.push_back(to_point(p));
  const std::size_t n = points.size();
  // Along the meridian: the signed turn (left, towards the axis on a profile going up the
  // outside, is positive) over the mean length of the two segments; an end takes its neighbour's.
  std::vector<double> meridian(n, 0.0);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const Point2 a = points[i] - points[i - 1], b = points[i + 1] - points[i];
    const double turn = std::atan2(a.r * b.y - a.y * b.r, a.r * b.r + a.y * b.y);
    meridian[i] = turn / (0.5 * (length(a) + length(b)));
  }
  if (n > 2) {
    meridian[0] = meridian[1];
    meridian[n - 1] = meridian[n - 2];
  }
  const std::size_t columns = static_cast<std::size_t>(segments) + 1;
  std::vector<surface::Curvature> out(n * columns);
  for (std::size_t i = 0; i < n; ++i) {
    const Point2 normal = profile_normal(points, i);
    const Point2 tangent{-normal.y, normal.r};  // the normal turned back counter-clockwise
    const double around = points[i].r > 1e-9 ? normal.r / points[i].r : meridian[i];
    for (std::size_t j = 0; j < columns; ++j) {
      const double angle = 2.0 * kPi * static_cast<double>(j) / segments;
      const Vec3f along = vec3(static_cast<float>(tangent.r * std::cos(angle)), static_cast<float>(tangent.y),
                               static_cast<float>(tangent.r * std::sin(angle)));
      const Vec3f circle = vec3(static_cast<float>(-std::sin(angle)), 0.0f, static_cast<float>(std::cos(angle)));
      surface::Curvature& c = out[i * columns + j];
      const bool meridian_first = meridian[i] >= around;
      c.k1 = static_cast<float>(meridian_first ? meridian[i] : around);
      c.k2 = static_cast<float>(meridian_first ? around : meridian[i]);
      c.direction = meridian_first ? along : circle;
      c.mean = 0.5f * (c.k1 + c.k2);
      c.gaussian = c.k1 * c.k2;
    }
  }
  return out;
}

}  // namespace proctex::render
