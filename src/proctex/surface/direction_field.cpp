#include "proctex/surface/direction_field.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "proctex/base/error.h"
#include "proctex/base/parallel.h"
#include "proctex/base/transform.h"

namespace proctex::surface {
namespace {

// A direction under a fifth of a unit along the tangent plane is too close to the normal to say
// which way the field goes there.
constexpr float kTangentEnough = 0.2f;

std::uint32_t nearest_point(const CellGraph& cells, const Vec3f& p) {
  std::uint32_t best = 0;
  float best_d = std::numeric_limits<float>::infinity();
  for (std::uint32_t i = 0; i < cells.size(); ++i) {
    const Vec3f d = cells.sites[i].position - p;
    if (dot(d, d) < best_d) {
      best_d = dot(d, d);
      best = i;
    }
  }
  return best;
}

// The axis least along the normal, made tangent.
Vec3f any_tangent(const Vec3f& normal) {
  int axis = 0;
  for (int k = 1; k < 3; ++k)
    if (std::fabs(normal[k]) < std::fabs(normal[axis])) axis = k;
  Vec3f a{};
  a[axis] = 1.0f;
  const Vec3f t = a - normal * dot(a, normal);
  return t * (1.0f / length(t));
}

}  // namespace

Vec3f tangent_direction(const Vec3f& direction, const Vec3f& normal) {
  const Vec3f t = direction - normal * dot(direction, normal);
  const float l = length(t), full = length(direction);
  if (!(full > 0.0f) || l < kTangentEnough * full) return Vec3f{};
  return t * (1.0f / l);
}

std::vector<Vec3f> smooth_directions(const CellGraph& cells, std::vector<Vec3f> field, const std::vector<char>& fixed,
                                     int passes, int threads) {
  std::vector<Vec3f> next(field.size());
  for (int pass = 0; pass < passes; ++pass) {
    parallel_for_chunks(cells.size(), 2048, threads, [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i) {
        if (fixed[i]) {
          next[i] = field[i];
          continue;
        }
        Vec3f sum{};
        for (std::uint32_t k = cells.offsets[i]; k < cells.offsets[i + 1]; ++k) sum = sum + field[cells.neighbours[k]];
        const Vec3f t = tangent_direction(sum, cells.normals[i]);
        next[i] = dot(t, t) > 0.0f ? t : field[i];  // neighbours that cancel: keep the old direction
      }
    });
    field.swap(next);
  }
  return field;
}

std::vector<std::vector<Vec3f>> hierarchy_directions(const PointHierarchy& h, const std::vector<DirectionKey>& keys,
                                                     const std::vector<Vec3f>& guide, int passes, int threads) {
  const int levels = h.level_count();
  std::vector<std::vector<Vec3f>> out(static_cast<std::size_t>(levels));
  std::vector<Vec3f> previous;  // the coarser level's field
  bool any_fixed = false;
  for (int l = levels - 1; l >= 0; --l) {
    const CellGraph& cells = h.levels[static_cast<std::size_t>(l)];
    const std::size_t n = cells.size();
    std::vector<Vec3f> field(n);
    std::vector<char> fixed(n, 0);
    // Carried from the coarser level: its points keep their vectors, new ones start from the mean
    // of their coarser neighbours' (or stay unknown until the smoothing reaches them).
    const std::size_t kept = previous.size();
    for (std::size_t i = 0; i < kept; ++i) field[i] = tangent_direction(previous[i], cells.normals[i]);
    for (std::size_t i = kept; i < n; ++i) {
      Vec3f sum{};
      for (std::uint32_t k = cells.offsets[i]; k < cells.offsets[i + 1]; ++k)
        if (cells.neighbours[k] < kept) sum = sum + previous[cells.neighbours[k]];
      field[i] = tangent_direction(sum, cells.normals[i]);
    }
    if (!guide.empty())
      for (std::size_t i = 0; i < n; ++i) {
        const Vec3f t = tangent_direction(guide[i], cells.normals[i]);
        if (dot(t, t) > 0.0f) field[i] = t, fixed[i] = 1;
      }
    if (l == levels - 1)
      for (const DirectionKey& key : keys) {
        const std::uint32_t i = nearest_point(cells, key.position);
        const Vec3f t = tangent_direction(key.direction, cells.normals[i]);
        if (dot(t, t) > 0.0f) field[i] = t, fixed[i] = 1;
      }
    for (char f : fixed) any_fixed = any_fixed || f;
    if (!any_fixed)
      throw UserError("the direction field has no key direction that lies along the surface (every key is along "
                      "its point's normal)");
    // The coarsest level is filled from a few keys: as many passes as it takes to cross it.
    const int level_passes = l == levels - 1 ? std::max(passes, static_cast<int>(std::sqrt(static_cast<double>(n))) * 2) : passes;
    std::vector<Vec3f> smoothed = smooth_directions(cells, std::move(field), fixed, level_passes, threads);
    // A part of the surface no key reaches (another component) still gets a unit tangent vector.
    for (std::size_t i = 0; i < n; ++i)
      if (dot(smoothed[i], smoothed[i]) == 0.0f) smoothed[i] = any_tangent(cells.normals[i]);
    out[static_cast<std::size_t>(l)] = std::move(smoothed);
    previous = out[static_cast<std::size_t>(l)];
  }
  return out;
}

bool is_direction_preset(std::string_view spec) {
  const bool along = spec.starts_with("along-"), around = spec.starts_with("around-");
  return (along || around) && spec.size() == (along ? 7u : 8u) && spec.back() >= 'x' && spec.back() <= 'z';
}

std::vector<Vec3f> preset_directions(std::string_view spec, const CellGraph& cells) {
  if (!is_direction_preset(spec))
    throw UserError("--direction " + std::string(spec) +
                    ": give along-x|y|z, around-x|y|z or a PTL texture with `out vec3 direction`");
  const bool along = spec.starts_with("along-");
  Vec3f axis{};
  axis[spec.back() - 'x'] = 1.0f;
  Vec3f lo = cells.sites[0].position, hi = lo;
  for (const auto& s : cells.sites)
    for (int c = 0; c < 3; ++c) lo[c] = std::min(lo[c], s.position[c]), hi[c] = std::max(hi[c], s.position[c]);
  const Vec3f centre = (lo + hi) * 0.5f;
  std::vector<Vec3f> out(cells.size());
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const Vec3f d = along ? axis : cross(axis, cells.sites[i].position - centre);
    const Vec3f n = cells.normals[i];
    out[i] = normalize(d - n * dot(d, n));
  }
  return out;
}

}  // namespace proctex::surface
