#include "proctex/surface/field.h"

#include <cmath>
#include <limits>

#include "proctex/base/error.h"

namespace proctex::surface {

CellSamples::CellSamples(std::vector<Vec3f> positions, std::vector<Vec3f> normals,
                         std::vector<std::string> names, std::vector<std::vector<float>> values,
                         float spacing)
    : positions_(std::move(positions)), normals_(std::move(normals)), names_(std::move(names)),
      values_(std::move(values)), spacing_(spacing), reach_(2.0f * spacing),
      grid_(positions_, 2.0f * reach_) {
  if (!(spacing > 0.0f) || !std::isfinite(spacing)) throw UserError("internal: cell spacing must be positive");
  for (const auto& v : values_)
    if (v.size() != positions_.size()) throw UserError("internal: a field needs one value per cell");
}

int CellSamples::find(const std::string& name) const {
  for (std::size_t i = 0; i < names_.size(); ++i)
    if (names_[i] == name) return static_cast<int>(i);
  return -1;
}

float CellSamples::sample(int field, const Vec3f& p, const Vec3f* n) const {
  const std::vector<float>& v = values_[static_cast<std::size_t>(field)];
  const float inv = 1.0f / reach_;
  double sum = 0.0, weights = 0.0;
  grid_.for_each_near(p, reach_, [&](std::uint32_t i, float d2) {
    if (n && !normals_.empty() && dot(normals_[i], *n) <= 0.0f) return;
    const float x = std::sqrt(d2) * inv;
    const float w = 1.0f - x * x * (3.0f - 2.0f * x);
    sum += static_cast<double>(w) * v[i];
    weights += w;
  });
  if (weights > 0.0) return static_cast<float>(sum / weights);
  const long i = nearest(p, n);
  return i >= 0 ? v[static_cast<std::size_t>(i)] : 0.0f;
}

void CellSamples::sample(int field, std::size_t count, const float* const p[3], const float* const n[3],
                         float* out) const {
  for (std::size_t i = 0; i < count; ++i) {
    const Vec3f point{{p[0][i], p[1][i], p[2][i]}};
    if (n && n[0]) {
      const Vec3f normal{{n[0][i], n[1][i], n[2][i]}};
      out[i] = sample(field, point, &normal);
    } else {
      out[i] = sample(field, point, nullptr);
    }
  }
}

long CellSamples::nearest(const Vec3f& p, const Vec3f* n) const {
  long best = -1;
  float best_d2 = std::numeric_limits<float>::infinity();
  grid_.for_each_near(p, 2.0f * reach_, [&](std::uint32_t i, float d2) {
    if (n && !normals_.empty() && dot(normals_[i], *n) <= 0.0f) return;
    if (d2 < best_d2 || (d2 == best_d2 && static_cast<long>(i) < best)) best_d2 = d2, best = i;
  });
  return best;
}

}  // namespace proctex::surface
