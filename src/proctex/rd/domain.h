#pragma once
// Where a reaction-diffusion model runs: a regular grid of width x height cells (row 0 at the
// top, as image rows), or the cells of a surface (surface::CellGraph, Turk 1991), which a model
// sees as `cells` in one row: its reaction runs over spans of cells exactly as over grid rows,
// and a Grid of cells x 1 holds its state. What a start needs to know of the place (a disc in
// the middle, random patches, the cells' positions) is asked of the domain, so one model runs on
// either.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "proctex/base/hash.h"
#include "proctex/image/image.h"
#include "proctex/surface/cells.h"

namespace proctex::rd {

// How the simulation starts. Random: the model's own start (its equilibrium, with the model's
// randomness). Spot: that start disturbed in a disc at the centre. Image: disturbed by the
// image's luminance (0: not at all, 1: fully), resampled to the grid (grids only).
struct InitialState {
  enum class Kind { Random, Spot, Image } kind = Kind::Random;
  const image::Image* image = nullptr;  // Kind::Image
};

class Domain {
 public:
  static Domain grid(int width, int height);
  // `graph` must outlive the domain.
  static Domain cells(const surface::CellGraph& graph);

  bool is_grid() const { return graph_ == nullptr; }
  int width() const { return width_; }    // a surface: the number of cells
  int height() const { return height_; }  // a surface: 1
  std::size_t cell_count() const {
    return static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_);
  }
  const surface::CellGraph* graph() const { return graph_; }

  // The disturbance weight of each cell for a start: 0 for Random; 1 in a disc for Spot (on a
  // grid of radius min(w, h) / 20 cells at the centre; on a surface of sqrt(cells) / 20 cell
  // spacings about the cell nearest the middle of the bounding box, the same share of the
  // cells); the image's luminance for Image. UserError for an image start on a surface.
  std::vector<float> disturbance(const InitialState& init) const;

  // Sets weight to 1 in `count` patches of about `area` cells at random places: squares of
  // sqrt(area) x sqrt(area) cells on a grid (wrapping), discs of that area on a surface.
  void add_patches(std::vector<float>& weight, int count, int area, SplitMix64& random) const;

  // Position of cell i: on a grid ((x + 0.5) / w, 1 - (y + 0.5) / h, 0), on a surface its site.
  Vec3f position(std::size_t i) const;

 private:
  // Cells within `radius` of cell `centre`, found through the neighbour graph.
  void mark_disc(std::vector<float>& weight, std::uint32_t centre, float radius) const;

  int width_ = 0, height_ = 0;
  const surface::CellGraph* graph_ = nullptr;
};

}  // namespace proctex::rd
