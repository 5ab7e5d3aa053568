#include "proctex/rd/domain.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "proctex/base/error.h"
#include "proctex/base/transform.h"
#include "proctex/rd/resample.h"

namespace proctex::rd {

Domain Domain::grid(int width, int height) {
  Domain d;
  d.width_ = width;
  d.height_ = height;
  return d;
}

Domain Domain::cells(const surface::CellGraph& graph) {
  Domain d;
  d.width_ = static_cast<int>(graph.size());
  d.height_ = 1;
  d.graph_ = &graph;
  return d;
}

Vec3f Domain::position(std::size_t i) const {
  if (graph_) return graph_->sites[i].position;
  const std::size_t w = static_cast<std::size_t>(width_);
  return vec3((static_cast<float>(i % w) + 0.5f) / static_cast<float>(width_),
              1.0f - (static_cast<float>(i / w) + 0.5f) / static_cast<float>(height_), 0.0f);
}

void Domain::mark_disc(std::vector<float>& weight, std::uint32_t centre, float radius) const {
  const Vec3f c = graph_->sites[centre].position;
  std::vector<std::uint32_t> queue{centre};
  std::vector<std::uint8_t> seen(graph_->size(), 0);
  seen[centre] = 1;
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const std::uint32_t i = queue[head];
    weight[i] = 1.0f;
    for (std::uint32_t k = graph_->offsets[i]; k < graph_->offsets[i + 1]; ++k) {
      const std::uint32_t j = graph_->neighbours[k];
      if (seen[j] || length(graph_->sites[j].position - c) > radius) continue;
      seen[j] = 1;
      queue.push_back(j);
    }
  }
}

std::vector<float> Domain::disturbance(const InitialState& init) const {
  std::vector<float> weight(cell_count(), 0.0f);
  if (init.kind == InitialState::Kind::Spot) {
    if (graph_) {
      Vec3f lo = graph_->sites[0].position, hi = lo;
      for (const auto& s : graph_->sites)
        for (int c = 0; c < 3; ++c) lo[c] = std::min(lo[c], s.position[c]), hi[c] = std::max(hi[c], s.position[c]);
      const Vec3f middle = (lo + hi) * 0.5f;
      std::uint32_t centre = 0;
      float best = std::numeric_limits<float>::infinity();
      for (std::uint32_t i = 0; i < graph_->size(); ++i) {
        const float d = length(graph_->sites[i].position - middle);
        if (d < best) best = d, centre = i;
      }
      mark_disc(weight, centre, std::sqrt(static_cast<float>(graph_->size())) / 20.0f * graph_->spacing);
      return weight;
    }
    const float radius = static_cast<float>(std::min(width_, height_)) / 20.0f;
    const float cx = static_cast<float>(width_) / 2.0f, cy = static_cast<float>(height_) / 2.0f;
    for (int y = 0; y < height_; ++y) {
      for (int x = 0; x < width_; ++x) {
        const float dx = static_cast<float>(x) + 0.5f - cx, dy = static_cast<float>(y) + 0.5f - cy;
        if (dx * dx + dy * dy <= radius * radius)
          weight[static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) +
                 static_cast<std::size_t>(x)] = 1.0f;
      }
    }
  } else if (init.kind == InitialState::Kind::Image) {
    if (graph_)
      throw SettingError("init", "IMAGE", ": a start from an image needs a grid; on a mesh use random or spot");
    weight = resample_luminance(*init.image, width_, height_);
    for (float& w : weight) w = std::clamp(w, 0.0f, 1.0f);
  }
  return weight;
}

void Domain::add_patches(std::vector<float>& weight, int count, int area, SplitMix64& random) const {
  if (graph_) {
    const float radius = std::sqrt(static_cast<float>(area) / std::numbers::pi_v<float>) * graph_->spacing;
    for (int q = 0; q < count; ++q)
      mark_disc(weight, random.below(static_cast<std::uint32_t>(graph_->size())), radius);
    return;
  }
  const int side = std::max(1, static_cast<int>(std::lround(std::sqrt(static_cast<float>(area)))));
  for (int q = 0; q < count; ++q) {
    const int x0 = static_cast<int>(random.below(static_cast<std::uint32_t>(width_)));
    const int y0 = static_cast<int>(random.below(static_cast<std::uint32_t>(height_)));
    for (int dy = 0; dy < side; ++dy)
      for (int dx = 0; dx < side; ++dx)
        weight[static_cast<std::size_t>((y0 + dy) % height_) * static_cast<std::size_t>(width_) +
               static_cast<std::size_t>((x0 + dx) % width_)] = 1.0f;
  }
}

}  // namespace proctex::rd
