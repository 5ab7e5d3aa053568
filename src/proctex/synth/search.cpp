#include "proctex/synth/search.h"

#include <nanoflann.hpp>

#include <algorithm>
#include <vector>

namespace proctex::synth {

// nanoflann's dataset interface over the rows of a VectorSet.
struct VectorSetAdaptor {
  const VectorSet* set;
  std::size_t kdtree_get_point_count() const { return set->size(); }
  float kdtree_get_pt(std::size_t index, std::size_t dim) const { return set->row(index)[dim]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};

class KdTree {
 public:
  using Index = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, VectorSetAdaptor>,
                                                     VectorSetAdaptor, -1, std::uint32_t>;
  explicit KdTree(const VectorSet& set)
      : adaptor_{&set}, index_(set.dims, adaptor_, nanoflann::KDTreeSingleIndexAdaptorParams(16)) {}
  // eps > 0: nanoflann's approximate search, whose answers are within (1 + eps) of the true
  // distances.
  std::size_t knn(const float* query, std::size_t k, std::uint32_t* indices, float* distances, float eps = 0.0f) const {
    nanoflann::KNNResultSet<float, std::uint32_t> result(k);
    result.init(indices, distances);
    index_.findNeighbors(result, query, nanoflann::SearchParams(32, eps));
    return result.size();
  }

 private:
  VectorSetAdaptor adaptor_;
  Index index_;
};

Match nearest_brute_force(const VectorSet& set, const float* query) {
  Match best;
  for (std::size_t i = 0; i < set.size(); ++i) {
    const float d = distance2(set.row(i), query, set.dims);
    if (d < best.distance2) best = Match{static_cast<std::uint32_t>(i), d};
  }
  return best;
}

TreeSearch::TreeSearch(const VectorSet& set, double variance_share, int max_dims, int rerank)
    : set_(&set), pca_(principal_axes(set)), rerank_(std::max(1, rerank)) {
  const int keep = std::clamp(pca_.axes_for(variance_share), 1, std::min(max_dims, set.dims));
  reduced_ = project_all(set, pca_, keep);
  tree_ = std::make_unique<KdTree>(reduced_);
}

TreeSearch::~TreeSearch() = default;
TreeSearch::TreeSearch(TreeSearch&&) noexcept = default;

Match TreeSearch::nearest(const float* query) const {
  std::uint32_t index = 0;
  nearest_k(query, 1, {}, &index, 0);
  return Match{index, distance2(set_->row(index), query, set_->dims)};
}

void TreeSearch::nearest_k(const float* query, int k, const std::function<bool(std::uint32_t)>& excluded,
                           std::uint32_t* out, std::uint32_t pad) const {
  std::vector<float> q(static_cast<std::size_t>(reduced_.dims));
  pca_.project(query, q.data(), reduced_.dims);
  const std::size_t wanted = k == 1 && !excluded ? static_cast<std::size_t>(rerank_)
                                                 : 2 * static_cast<std::size_t>(k) + 8;
  std::vector<std::uint32_t> indices(wanted);
  std::vector<float> distances(wanted);
  // Only the many-neighbour (k-coherence) queries are approximate; the ranking below is exact.
  const std::size_t found = tree_->knn(q.data(), wanted, indices.data(), distances.data(), k > 1 ? 2.0f : 0.0f);
  std::vector<Match> ranked;
  for (std::size_t i = 0; i < found; ++i) {
    if (excluded && excluded(indices[i])) continue;
    ranked.push_back(Match{indices[i], distance2(set_->row(indices[i]), query, set_->dims)});
  }
  std::sort(ranked.begin(), ranked.end(), [](const Match& a, const Match& b) {
    return a.distance2 < b.distance2 || (a.distance2 == b.distance2 && a.index < b.index);
  });
  for (int i = 0; i < k; ++i) out[i] = static_cast<std::size_t>(i) < ranked.size() ? ranked[static_cast<std::size_t>(i)].index : pad;
}

ExactSearch::ExactSearch(const VectorSet& set) : pca_(principal_axes(set)) {
  // All the axes, then zeros up to a multiple of 8 (the scan below takes 8 at a time).
  const VectorSet all_axes = project_all(set, pca_, set.dims);
  rotated_.dims = (set.dims + 7) / 8 * 8;
  rotated_.data.assign(set.size() * static_cast<std::size_t>(rotated_.dims), 0.0f);
  for (std::size_t i = 0; i < set.size(); ++i)
    std::copy(all_axes.row(i), all_axes.row(i) + set.dims, rotated_.row(i));
  leading_ = project_all(set, pca_, std::min(set.dims, 8));
  tree_ = std::make_unique<KdTree>(leading_);
}

ExactSearch::~ExactSearch() = default;
ExactSearch::ExactSearch(ExactSearch&&) noexcept = default;

Match ExactSearch::nearest(const float* query, const std::function<bool(std::uint32_t)>& excluded) const {
  const int dims = rotated_.dims;
  std::vector<float> q(static_cast<std::size_t>(dims), 0.0f);
  pca_.project(query, q.data(), pca_.dims);
  Match best;
  // First guess: the tree's nearest on the leading axes that is not excluded.
  constexpr std::size_t kGuesses = 8;
  std::uint32_t indices[kGuesses];
  float distances[kGuesses];
  const std::size_t found = tree_->knn(q.data(), kGuesses, indices, distances);
  for (std::size_t k = 0; k < found; ++k) {
    if (excluded && excluded(indices[k])) continue;
    const float d = distance2(rotated_.row(indices[k]), q.data(), dims);
    if (d < best.distance2) best = Match{indices[k], d};
  }
  // Then every vector, abandoning each once its partial sum passes the best. Eight values at a
  // time, summed in a fixed tree, so the compiler can use vector registers and the result stays
  // the same on every machine.
  for (std::size_t i = 0; i < rotated_.size(); ++i) {
    const float* row = rotated_.row(i);
    float sum = 0.0f;
    int k = 0;
    for (; k < dims && sum <= best.distance2; k += 8) {
      float part[8];
      for (int j = 0; j < 8; ++j) {
        const float d = row[k + j] - q[static_cast<std::size_t>(k + j)];
        part[j] = d * d;
      }
      sum += ((part[0] + part[1]) + (part[2] + part[3])) + ((part[4] + part[5]) + (part[6] + part[7]));
    }
    if (k < dims || sum > best.distance2) continue;
    if (sum == best.distance2 && i >= best.index) continue;
    if (excluded && excluded(static_cast<std::uint32_t>(i))) continue;
    best = Match{static_cast<std::uint32_t>(i), sum};
  }
  return best;
}

}  // namespace proctex::synth
