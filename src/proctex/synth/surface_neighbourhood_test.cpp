// Flattened neighbourhoods: on a plane they are the image's neighbourhoods exactly; the causal
// mask follows what is coloured; another sheet close by lends nothing.
#include "proctex/synth/surface_neighbourhood.h"

#include <gtest/gtest.h>

#include "proctex/synth/neighbourhood.h"
#include "proctex/synth/synth_test_util.h"

namespace proctex::synth {
namespace {

// A w x h grid of vertices at spacing `step` in the plane z = height, two triangles per square,
// with the image's pixel (x, y) as vertex x + y w's values (image y runs along +y in space).
void add_grid(LevelMesh& m, std::vector<float>& values, const image::Image& image, float step, float height) {
  const std::uint32_t base = static_cast<std::uint32_t>(m.positions.size());
  const int w = image.width, h = image.height;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      m.positions.push_back({step * static_cast<float>(x), step * static_cast<float>(y), height});
      m.normals.push_back({0, 0, 1});
      for (int c = 0; c < image.channels; ++c) values.push_back(image.at(x, y, c));
    }
  for (int y = 0; y + 1 < h; ++y)
    for (int x = 0; x + 1 < w; ++x) {
      const std::uint32_t v = base + static_cast<std::uint32_t>(y * w + x);
      const std::uint32_t right = v + 1, down = v + static_cast<std::uint32_t>(w);
      m.triangles.push_back({v, right, down + 1});
      m.triangles.push_back({v, down + 1, down});
    }
}

// One image painted on a planar grid, as a level mesh with its vertex values.
struct PaintedPlane {
  LevelMesh mesh;
  std::vector<float> values;
};

PaintedPlane painted_plane(const image::Image& image, float step) {
  LevelMesh grid;
  PaintedPlane out;
  add_grid(grid, out.values, image, step, 0.0f);
  out.mesh = level_mesh(grid.positions, grid.normals, grid.triangles);
  return out;
}

TEST(Flatten, OnAPlaneTheNeighbourhoodIsTheImagesExactly) {
  const image::Image image = test_texture(20, 16, 3, 4);
  const PaintedPlane plane = painted_plane(image, 0.25f);
  const LevelMesh& m = plane.mesh;
  const std::vector<float>& values = plane.values;
  FlattenScratch scratch;
  const int n = 5;
  std::vector<float> out(n * n * 3), expected(n * n * 3);
  std::vector<std::uint8_t> known(n * n);
  for (int cy = 2; cy < 14; ++cy)
    for (int cx = 2; cx < 18; ++cx) {
      const FlatFrame frame{static_cast<std::uint32_t>(cy * 20 + cx), {1, 0, 0}, 0.25f, n};
      flatten(m, frame, values.data(), 3, nullptr, out.data(), known.data(), scratch);
      gather(image, cx, cy, square_offsets(n), Edges::mirror, expected.data());
      for (int s = 0; s < n * n; ++s) ASSERT_EQ(known[static_cast<std::size_t>(s)], 1) << cx << "," << cy << " sample " << s;
      ASSERT_EQ(out, expected) << cx << "," << cy;
    }
}

TEST(Flatten, AFieldTurnedAQuarterTurnsTheNeighbourhood) {
  const image::Image image = test_texture(12, 12, 1, 2);
  const PaintedPlane plane = painted_plane(image, 1.0f);
  const LevelMesh& m = plane.mesh;
  const std::vector<float>& values = plane.values;
  FlattenScratch scratch;
  std::vector<float> out(9);
  std::vector<std::uint8_t> known(9);
  // along = +y: the grid's x runs up the image's y, and its y (normal x along) runs along -x.
  flatten(m, FlatFrame{6 * 12 + 6, {0, 1, 0}, 1.0f, 3}, values.data(), 1, nullptr, out.data(), known.data(), scratch);
  for (int j = -1; j <= 1; ++j)
    for (int i = -1; i <= 1; ++i) EXPECT_EQ(out[static_cast<std::size_t>((j + 1) * 3 + i + 1)], image.at(6 - j, 6 + i));
}

TEST(Flatten, OnlyTrianglesWithEveryCornerColouredCount) {
  const image::Image image = test_texture(10, 10, 1, 3);
  const PaintedPlane plane = painted_plane(image, 1.0f);
  const LevelMesh& m = plane.mesh;
  const std::vector<float>& values = plane.values;
  // Coloured: the rows above the centre (scanline order), as in a causal neighbourhood.
  std::vector<char> coloured(100, 0);
  for (int v = 0; v < 5 * 10; ++v) coloured[static_cast<std::size_t>(v)] = 1;
  FlattenScratch scratch;
  std::vector<float> out(25);
  std::vector<std::uint8_t> known(25);
  flatten(m, FlatFrame{5 * 10 + 5, {1, 0, 0}, 1.0f, 5}, values.data(), 1, &coloured, out.data(), known.data(), scratch);
  for (int j = 0; j < 5; ++j)
    for (int i = 0; i < 5; ++i) {
      // Samples on rows y <= 4 lie in triangles of coloured rows only (row 4's samples sit on
      // the edge shared with row 3's triangles); the centre row's triangles reach row 5.
      const bool expect_known = j + 3 <= 4;
      EXPECT_EQ(known[static_cast<std::size_t>(j * 5 + i)], expect_known ? 1 : 0) << i << "," << j;
    }
}

TEST(Flatten, ACloseSheetLendsNothing) {
  LevelMesh two;
  std::vector<float> values;
  add_grid(two, values, image::Image(9, 9, 1, 0.0f), 1.0f, 0.0f);
  add_grid(two, values, image::Image(9, 9, 1, 1.0f), 1.0f, 0.3f);  // closer than the spacing
  const LevelMesh m = level_mesh(two.positions, two.normals, two.triangles);
  FlattenScratch scratch;
  std::vector<float> out(49);
  std::vector<std::uint8_t> known(49);
  flatten(m, FlatFrame{4 * 9 + 4, {1, 0, 0}, 1.0f, 7}, values.data(), 1, nullptr, out.data(), known.data(), scratch);
  for (float v : out) EXPECT_EQ(v, 0.0f);
}

}  // namespace
}  // namespace proctex::synth
