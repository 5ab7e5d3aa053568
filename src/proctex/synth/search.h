#pragma once
// Nearest-neighbourhood search over a VectorSet, three ways:
//   nearest_brute_force   every vector, in order: the ground truth (Wei-Levoy's exhaustive search).
//   TreeSearch            approximate: a k-d tree (nanoflann) over the vectors reduced by PCA to
//                         the axes holding most of the variance, then the few nearest there
//                         compared in full. Wei and Levoy used tree-structured vector
//                         quantisation; a k-d tree on PCA-reduced vectors is what later work
//                         (Hertzmann et al. 2001, Liang et al. 2001) settled on, nanoflann is the
//                         project's k-d tree, and its error can be measured against the ground truth.
//   ExactSearch           exact, and much faster than brute force on texture neighbourhoods: the
//                         vectors rotated onto their principal axes (distances unchanged), a first
//                         guess from a k-d tree on the leading axes, then every vector with its
//                         partial sum abandoned once it passes the best so far. The score uses it.
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>

#include "proctex/synth/vector_set.h"

namespace proctex::synth {

struct Match {
  std::uint32_t index = 0;
  float distance2 = std::numeric_limits<float>::infinity();
};

// Ties go to the lowest index.
Match nearest_brute_force(const VectorSet& set, const float* query);

class KdTree;  // nanoflann's index over a VectorSet (search.cpp)

class TreeSearch {
 public:
  // Keeps the fewest axes holding `variance_share` of the variance, at most max_dims.
  explicit TreeSearch(const VectorSet& set, double variance_share = 0.97, int max_dims = 24, int rerank = 4);
  ~TreeSearch();
  TreeSearch(TreeSearch&&) noexcept;
  Match nearest(const float* query) const;
  // The k nearest that `excluded` does not reject, nearest first (ties: lowest index), from the
  // 2k + 8 nearest in the reduced space (for k > 1 found approximately, within 3 times the true
  // distances there); rows with fewer found are padded with `pad`.
  void nearest_k(const float* query, int k, const std::function<bool(std::uint32_t)>& excluded,
                 std::uint32_t* out, std::uint32_t pad) const;
  int reduced_dims() const { return reduced_.dims; }

 private:
  const VectorSet* set_;
  Pca pca_;
  VectorSet reduced_;
  int rerank_;
  std::unique_ptr<KdTree> tree_;
};

class ExactSearch {
 public:
  explicit ExactSearch(const VectorSet& set);
  ~ExactSearch();
  ExactSearch(ExactSearch&&) noexcept;
  // The nearest vector whose index `excluded` does not reject (no predicate: any).
  Match nearest(const float* query, const std::function<bool(std::uint32_t)>& excluded = {}) const;

 private:
  Pca pca_;
  VectorSet rotated_;   // every vector on all the axes, by decreasing variance
  VectorSet leading_;   // the first few axes, for the tree's first guess
  std::unique_ptr<KdTree> tree_;
};

}  // namespace proctex::synth
