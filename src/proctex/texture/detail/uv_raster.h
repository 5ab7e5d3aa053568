#pragma once
// Rasterising triangles of a UV layout over a grid of samples, exactly.
//
// Sample (x, y) of a width x height grid (y = 0 the top row) has its centre at
// u = (x + 0.5) / width, v = 1 - (y + 0.5) / height, as bake.h's pixels. A triangle's corners are
// snapped to 1/65536 of a sample (fixed point, like a GPU's sub-pixel grid, with more bits) and
// its edge functions are evaluated exactly in integers (64-bit, or 128-bit for a triangle over
// 8192 samples across), so the only rounding is the snapping, which is the same for every
// triangle that shares a corner's uv. A sample centre that lies exactly on an edge belongs to the
// triangle on one side only, chosen by the edge's direction (a tie rule like D3D's top-left rule:
// it counts a centre as inside when the centre moved by (-e, e^2), e infinitesimal, is inside, so
// of the two directions of a line exactly one owns it), and one on a corner to exactly one of the
// triangles around it. So triangles that tile a region of the UV plane cover every sample centre
// inside it exactly once.
#include <cstdint>

#include "proctex/base/vec.h"

namespace proctex::texture::detail {

__extension__ typedef __int128 EdgeValue;  // exact: products of two 60-bit differences

inline constexpr int kSubSampleBits = 16;
inline constexpr std::int64_t kSubSample = std::int64_t{1} << kSubSampleBits;
// |u| and |v| up to this keep every fixed-point coordinate within 60 bits for grids of up to
// 2^22 samples a side.
inline constexpr double kMaxUvMagnitude = 1048576.0;

struct UvRasterTriangle {
  // Corners in 1/65536 sample (x right, y down), ordered so that the area is positive.
  std::int64_t x[3], y[3];
  // Edge i runs from corner i to corner (i + 1) % 3; a sample is inside when every edge
  // function is >= bias[i] (0 for an edge that owns its line, 1 for one that does not).
  int bias[3];
  // The samples whose centres the snapped triangle's bounding box holds, clipped to the grid:
  // columns [x0, x1), rows [y0, y1); empty for a triangle off the grid.
  int x0, x1, y0, y1;
  // Whether the edge functions over the bounding box may leave 64 bits (a triangle more than
  // 8192 samples across), so that they need 128-bit arithmetic.
  bool wide;
};

// Sets up the triangle with uv corners a, b, c (|u|, |v| <= kMaxUvMagnitude) on a grid of
// width x height samples (each at most 2^22). Returns false when it covers no sample centre for
// certain: zero area after snapping, or a bounding box off the grid.
bool setup_uv_triangle(Vec2f a, Vec2f b, Vec2f c, int width, int height, UvRasterTriangle& out);

template <class Value, class Visit>
void scan_rows_as(const UvRasterTriangle& t, int y_begin, int y_end, Visit&& visit) {
  const std::int64_t py = static_cast<std::int64_t>(y_begin) * kSubSample + kSubSample / 2;
  const std::int64_t px = static_cast<std::int64_t>(t.x0) * kSubSample + kSubSample / 2;
  Value row[3], step_x[3], step_y[3];
  for (int i = 0; i < 3; ++i) {
    const int j = i == 2 ? 0 : i + 1;
    const Value dx = t.x[j] - t.x[i], dy = t.y[j] - t.y[i];
    // E(p) = dx (p.y - a.y) - dy (p.x - a.x): positive on the inside of a positive triangle.
    row[i] = dx * (py - t.y[i]) - dy * (px - t.x[i]) - t.bias[i];
    step_x[i] = -dy * kSubSample;
    step_y[i] = dx * kSubSample;
  }
  for (int y = y_begin; y < y_end; ++y) {
    Value e[3] = {row[0], row[1], row[2]};
    for (int x = t.x0; x < t.x1; ++x) {
      visit(x, y, (e[0] | e[1] | e[2]) >= 0);  // all three >= 0: no sign bit set
      for (int i = 0; i < 3; ++i) e[i] += step_x[i];
    }
    for (int i = 0; i < 3; ++i) row[i] += step_y[i];
  }
}

// Calls visit(x, y, inside) for every sample of rows [y_begin, y_end) (within [y0, y1)) in the
// triangle's bounding box, row by row, left to right, `inside` telling whether the triangle
// covers the sample's centre (a visitor can use it without a branch, which the ragged ends of
// small triangles' spans would mispredict).
template <class Visit>
void scan_rows(const UvRasterTriangle& t, int y_begin, int y_end, Visit&& visit) {
  if (t.wide)
    scan_rows_as<EdgeValue>(t, y_begin, y_end, visit);
  else
    scan_rows_as<std::int64_t>(t, y_begin, y_end, visit);
}

// Calls visit(x) for every sample x of row y whose centre the triangle covers, left to right.
template <class Visit>
void rasterize_row(const UvRasterTriangle& t, int y, Visit&& visit) {
  scan_rows(t, y, y + 1, [&](int x, int, bool inside) {
    if (inside) visit(x);
  });
}

}  // namespace proctex::texture::detail
