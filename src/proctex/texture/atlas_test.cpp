// The atlas baker: texels shaded at the surface points their uv belongs to, exact coverage with
// one owner per sample centre, quads with helper lanes, the gutter, thread independence, errors.
#include "proctex/texture/atlas.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <string>

#include "proctex/base/error.h"
#include "proctex/texture/points.h"

namespace proctex::texture {
namespace {

std::shared_ptr<const Texture> compile(const std::string& source) {
  const CompileResult result = Texture::compile(source, "test.ptl");
  EXPECT_TRUE(result.texture) << result.formatted();
  return result.texture;
}

const char* const kPositionTexture = "varying vec3 P;\nvoid main() { gl_FragColor = vec4(P, 1.0); }\n";
const char* const kMarble = R"(
uniform float Frequency = 3.0;
varying vec3 P;
void main() {
    float t = turbulence(P * 3.0, 6.0);
    float m = sin(3.14159265 * Frequency * (P.x + 0.9 * t));
    gl_FragColor = vec4(vec3(sqrt(abs(m))), 1.0);
}
)";

mesh::TriangleMesh unit_quad() {
  mesh::TriangleMesh m;
  m.positions = {{{0, 0, 0}}, {{1, 0, 0}}, {{1, 1, 0}}, {{0, 1, 0}}};
  m.uv = {{{0, 0}}, {{1, 0}}, {{1, 1}}, {{0, 1}}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  return m;
}

// A cube [-1, 1]^3 in the usual cross layout: 4 x 3 cells, the middle row -X, +Z, +X, -Z, +Y
// above +Z and -Y below it; faces neighbouring in the cross share their edge in space.
mesh::TriangleMesh cube_cross() {
  struct Face {
    int col, row;
    Vec3f origin, s, t;
  };
  const Face faces[6] = {
      {1, 1, {{-1, -1, 1}}, {{1, 0, 0}}, {{0, 1, 0}}},    // +Z
      {2, 1, {{1, -1, 1}}, {{0, 0, -1}}, {{0, 1, 0}}},    // +X
      {3, 1, {{1, -1, -1}}, {{-1, 0, 0}}, {{0, 1, 0}}},   // -Z
      {0, 1, {{-1, -1, -1}}, {{0, 0, 1}}, {{0, 1, 0}}},   // -X
      {1, 2, {{-1, 1, 1}}, {{1, 0, 0}}, {{0, 0, -1}}},    // +Y
      {1, 0, {{-1, -1, -1}}, {{1, 0, 0}}, {{0, 0, 1}}}};  // -Y
  mesh::TriangleMesh m;
  for (const Face& f : faces) {
    const auto base = static_cast<std::uint32_t>(m.positions.size());
    const Vec3f normal{{f.s[1] * f.t[2] - f.s[2] * f.t[1], f.s[2] * f.t[0] - f.s[0] * f.t[2],
                        f.s[0] * f.t[1] - f.s[1] * f.t[0]}};
    for (const auto& [a, b] : {std::pair{0, 0}, {1, 0}, {1, 1}, {0, 1}}) {
      m.positions.push_back(f.origin + f.s * (2.0f * static_cast<float>(a)) +
                            f.t * (2.0f * static_cast<float>(b)));
      m.normals.push_back(normal);
      m.uv.push_back({{(static_cast<float>(f.col) + static_cast<float>(a)) / 4.0f,
                       (static_cast<float>(f.row) + static_cast<float>(b)) / 3.0f}});
    }
    m.triangles.push_back({base, base + 1, base + 2});
    m.triangles.push_back({base, base + 2, base + 3});
  }
  return m;
}

// A unit sphere, `segments` around and `rings` from pole to pole, uv = (longitude, latitude):
// a seam column at u = 0 and 1, and one triangle per segment at each pole, whose pole corner
// sits at the segment's middle u (the rows at v = 0 and 1 are partly uncovered).
mesh::TriangleMesh uv_sphere(int segments, int rings) {
  mesh::TriangleMesh m;
  const float pi = 3.14159265358979f;
  for (int r = 0; r <= rings; ++r)
    for (int s = 0; s <= segments; ++s) {
      const float v = 1.0f - static_cast<float>(r) / static_cast<float>(rings);
      float u = static_cast<float>(s) / static_cast<float>(segments);
      if (r == 0 || r == rings) u = (static_cast<float>(s) + 0.5f) / static_cast<float>(segments);
      const float theta = pi * (1.0f - v), phi = 2.0f * pi * u;
      const Vec3f p{{std::sin(theta) * std::cos(phi), std::cos(theta), -std::sin(theta) * std::sin(phi)}};
      m.positions.push_back(p);
      m.normals.push_back(p);
      m.uv.push_back({{u, v}});
    }
  const auto index = [&](int r, int s) { return static_cast<std::uint32_t>(r * (segments + 1) + s); };
  for (int r = 0; r < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      if (r != 0) m.triangles.push_back({index(r, s), index(r + 1, s), index(r, s + 1)});
      if (r != rings - 1) m.triangles.push_back({index(r, s + 1), index(r + 1, s), index(r + 1, s + 1)});
    }
  return m;
}

// A grid of cells x cells quads whose corners lie on texel centres of a size x size atlas (so
// that many sample centres fall exactly on edges and corners), optionally jittered.
mesh::TriangleMesh texel_grid(int size, int first, int step, int cells, float jitter = 0.0f) {
  mesh::TriangleMesh m;
  std::mt19937 random(7);
  std::uniform_real_distribution<float> offset(-jitter, jitter);
  for (int j = 0; j <= cells; ++j)
    for (int i = 0; i <= cells; ++i) {
      const bool inner = i > 0 && j > 0 && i < cells && j < cells;
      const float di = inner ? offset(random) : 0.0f, dj = inner ? offset(random) : 0.0f;
      const float u = (static_cast<float>(first + i * step) + 0.5f + di) / static_cast<float>(size);
      const float v = 1.0f - (static_cast<float>(first + j * step) + 0.5f + dj) / static_cast<float>(size);
      m.positions.push_back({{u, v, 0.0f}});
      m.uv.push_back({{u, v}});
    }
  const auto index = [&](int i, int j) { return static_cast<std::uint32_t>(j * (cells + 1) + i); };
  for (int j = 0; j < cells; ++j)
    for (int i = 0; i < cells; ++i) {
      // Alternate the diagonal, so corners have both 4 and 8 triangles around them.
      if ((i + j) % 2 == 0) {
        m.triangles.push_back({index(i, j), index(i + 1, j), index(i + 1, j + 1)});
        m.triangles.push_back({index(i, j), index(i + 1, j + 1), index(i, j + 1)});
      } else {
        m.triangles.push_back({index(i, j), index(i + 1, j), index(i, j + 1)});
        m.triangles.push_back({index(i + 1, j), index(i + 1, j + 1), index(i, j + 1)});
      }
    }
  return m;
}

// A fan of `count` triangles around a corner on a texel centre, with outer corners at uneven
// angles, some of them on texel centres too.
mesh::TriangleMesh texel_fan(int size, int count) {
  mesh::TriangleMesh m;
  const float centre = (static_cast<float>(size / 2) + 0.5f) / static_cast<float>(size);
  m.positions.push_back({{centre, centre, 0}});
  m.uv.push_back({{centre, centre}});
  std::mt19937 random(3);
  std::uniform_real_distribution<float> jitter(-0.3f, 0.3f);
  for (int k = 0; k < count; ++k) {
    const float angle = 6.2831853f * (static_cast<float>(k) + 0.5f + jitter(random)) / static_cast<float>(count);
    float u = centre + 0.4f * std::cos(angle), v = centre + 0.4f * std::sin(angle);
    if (k % 3 == 0) {  // snap onto a texel centre
      u = (std::floor(u * static_cast<float>(size)) + 0.5f) / static_cast<float>(size);
      v = (std::floor(v * static_cast<float>(size)) + 0.5f) / static_cast<float>(size);
    }
    m.positions.push_back({{u, v, 0}});
    m.uv.push_back({{u, v}});
  }
  for (int k = 0; k < count; ++k)
    m.triangles.push_back({0, static_cast<std::uint32_t>(1 + k),
                           static_cast<std::uint32_t>(1 + (k + 1) % count)});
  return m;
}

struct Barycentric {
  double w[3];
  double min() const { return std::min({w[0], w[1], w[2]}); }
};

// In double precision, from scratch: the barycentric coordinates of uv (x, y) in triangle t.
Barycentric barycentric(const mesh::TriangleMesh& m, std::size_t t, double x, double y) {
  const auto& c = m.triangles[t];
  const double ax = m.uv[c[0]][0], ay = m.uv[c[0]][1], bx = m.uv[c[1]][0], by = m.uv[c[1]][1],
               cx = m.uv[c[2]][0], cy = m.uv[c[2]][1];
  const double area = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
  Barycentric b;
  b.w[0] = ((bx - x) * (cy - y) - (by - y) * (cx - x)) / area;
  b.w[1] = ((cx - x) * (ay - y) - (cy - y) * (ax - x)) / area;
  b.w[2] = 1.0 - b.w[0] - b.w[1];
  return b;
}

double texel_u(int i, int width) { return (i + 0.5) / width; }
double texel_v(int j, int height) { return 1.0 - (j + 0.5) / height; }

AtlasOptions options(int width, int height, int gutter = 0) {
  AtlasOptions o;
  o.width = width;
  o.height = height;
  o.gutter = gutter;
  return o;
}

// Every texel whose centre is strictly inside a UV triangle (by more than `margin` in barycentric
// terms) is covered; every one strictly outside all of them is not; no sample is covered twice.
void expect_exact_coverage(const mesh::TriangleMesh& m, int width, int height, const char* what) {
  const auto texture = compile("void main() { gl_FragColor = vec4(1.0); }");
  const vm::ParameterValues parameters(texture->executable());
  const AtlasImage atlas = bake_atlas(*texture, parameters, m, options(width, height));
  EXPECT_EQ(atlas.overlapping_samples, 0u) << what;
  constexpr double kMargin = 1e-6;
  int inside_checked = 0;
  for (int j = 0; j < height; ++j)
    for (int i = 0; i < width; ++i) {
      double best = -1e30;
      for (std::size_t t = 0; t < m.triangles.size(); ++t)
        best = std::max(best, barycentric(m, t, texel_u(i, width), texel_v(j, height)).min());
      const int covered = atlas.covered_samples[static_cast<std::size_t>(j * width + i)];
      EXPECT_LE(covered, 1) << what << " texel " << i << "," << j;
      if (best > kMargin) {
        EXPECT_EQ(covered, 1) << what << " texel " << i << "," << j << " inside but not covered";
        ++inside_checked;
      }
      if (best < -kMargin) {
        EXPECT_EQ(covered, 0) << what << " texel " << i << "," << j;
      }
    }
  EXPECT_GT(inside_checked, 0) << what;
}

TEST(Atlas, TexelIsTheInterpolatedSurfacePoint) {
  const auto position = compile(kPositionTexture);
  const auto marble = compile(kMarble);
  const vm::ParameterValues position_parameters(position->executable());
  const vm::ParameterValues marble_parameters(marble->executable());
  for (const auto& [name, m] : {std::pair{"quad", unit_quad()}, {"cube", cube_cross()},
                                {"sphere", uv_sphere(24, 12)}}) {
    const int width = 96, height = 72;
    const AtlasImage atlas = bake_atlas(*position, position_parameters, m, options(width, height));
    std::vector<std::array<float, 3>> points;
    std::vector<std::size_t> texels;
    for (int j = 0; j < height; ++j)
      for (int i = 0; i < width; ++i) {
        const std::size_t texel = static_cast<std::size_t>(j * width + i);
        if (!atlas.covered_samples[texel]) continue;
        // The triangle the centre lies in most deeply: on a shared edge P is the same.
        std::size_t best_t = 0;
        Barycentric best{{-1e30, 0, 0}};
        for (std::size_t t = 0; t < m.triangles.size(); ++t) {
          const Barycentric b = barycentric(m, t, texel_u(i, width), texel_v(j, height));
          if (b.min() > best.min()) {
            best = b;
            best_t = t;
          }
        }
        ASSERT_GT(best.min(), -1e-4) << name << " texel " << i << "," << j;
        const auto& c = m.triangles[best_t];
        for (int k = 0; k < 3; ++k) {
          const double p = best.w[0] * m.positions[c[0]][k] + best.w[1] * m.positions[c[1]][k] +
                           best.w[2] * m.positions[c[2]][k];
          EXPECT_NEAR(atlas.image.at(i, j, k), p, 1e-6) << name << " texel " << i << "," << j;
        }
        EXPECT_EQ(atlas.image.at(i, j, 3), 1.0f);
        points.push_back({atlas.image.at(i, j, 0), atlas.image.at(i, j, 1), atlas.image.at(i, j, 2)});
        texels.push_back(texel);
      }
    ASSERT_FALSE(points.empty());
    // Marble (no derivatives) at those points: the same bits as shading the points directly.
    const AtlasImage baked = bake_atlas(*marble, marble_parameters, m, options(width, height));
    const auto expected = evaluate_points(*marble, marble_parameters, points);
    for (std::size_t k = 0; k < texels.size(); ++k)
      for (int c = 0; c < 4; ++c)
        ASSERT_EQ(baked.image.pixels[texels[k] * 4 + static_cast<std::size_t>(c)], expected[k][c])
            << name << " texel " << texels[k];
  }
}

TEST(Atlas, EverySampleCentreIsCoveredOnce) {
  expect_exact_coverage(unit_quad(), 64, 64, "quad");
  expect_exact_coverage(unit_quad(), 33, 17, "quad 33x17");
  expect_exact_coverage(cube_cross(), 66, 51, "cube");  // u edges through texel centres
  expect_exact_coverage(uv_sphere(16, 8), 80, 40, "sphere 80x40");
  expect_exact_coverage(uv_sphere(16, 8), 64, 32, "sphere 64x32");  // corners on texel corners
  expect_exact_coverage(texel_grid(64, 3, 7, 8), 64, 64, "grid on texel centres");
  expect_exact_coverage(texel_grid(64, 3, 7, 8, 0.4f), 64, 64, "jittered grid");
  expect_exact_coverage(texel_fan(64, 9), 64, 64, "fan");
  // Triangles over 8192 samples across take the rasteriser's 128-bit path.
  expect_exact_coverage(unit_quad(), 9001, 3, "quad 9001x3");
}

TEST(Atlas, SharedEdgesAndCornersOnTexelCentresAreCoveredOnce) {
  // Inside the grid's outline every texel is covered exactly once, including the many whose
  // centres lie on edges and corners; outside it none.
  const int size = 64, first = 3, step = 7, cells = 8;
  const auto texture = compile("void main() { gl_FragColor = vec4(1.0); }");
  const vm::ParameterValues parameters(texture->executable());
  const AtlasImage atlas =
      bake_atlas(*texture, parameters, texel_grid(size, first, step, cells), options(size, size));
  EXPECT_EQ(atlas.overlapping_samples, 0u);
  const int last = first + step * cells;
  for (int j = 0; j < size; ++j)
    for (int i = 0; i < size; ++i) {
      const int covered = atlas.covered_samples[static_cast<std::size_t>(j * size + i)];
      if (i > first && i < last && j > first && j < last) {
        EXPECT_EQ(covered, 1) << i << "," << j;
      } else if (i < first || i > last || j < first || j > last) {
        EXPECT_EQ(covered, 0) << i << "," << j;
      }
    }
}

TEST(Atlas, SupersamplesAreCoverageWeighted) {
  // Only the lower-left half of the square: texels the diagonal crosses keep the full colour.
  mesh::TriangleMesh m = unit_quad();
  m.triangles = {{0, 1, 3}};
  const auto texture = compile("void main() { gl_FragColor = vec4(0.25, 0.5, 0.75, 1.0); }");
  const vm::ParameterValues parameters(texture->executable());
  AtlasOptions o = options(16, 16);
  o.spp = 4;
  const AtlasImage atlas = bake_atlas(*texture, parameters, m, o);
  int partial = 0;
  for (int j = 0; j < 16; ++j)
    for (int i = 0; i < 16; ++i) {
      const int covered = atlas.covered_samples[static_cast<std::size_t>(j * 16 + i)];
      if (covered > 0 && covered < 16) ++partial;
      if (covered == 0) {
        EXPECT_EQ(atlas.image.at(i, j, 3), 0.0f);
        continue;
      }
      EXPECT_FLOAT_EQ(atlas.image.at(i, j, 0), 0.25f);
      EXPECT_FLOAT_EQ(atlas.image.at(i, j, 1), 0.5f);
      EXPECT_FLOAT_EQ(atlas.image.at(i, j, 2), 0.75f);
      EXPECT_FLOAT_EQ(atlas.image.at(i, j, 3), 1.0f);
    }
  EXPECT_GE(partial, 16);  // the diagonal's texels (it runs through sample centres)
  EXPECT_EQ(atlas.covered_texels, static_cast<std::size_t>(16 * 17 / 2));
}

TEST(Atlas, DerivativesWorkOnBorderAndMixedQuads) {
  // On the unit quad, P.x = u and P.y = v: dFdx(P.x) and dFdy(P.y) are one texel everywhere,
  // in quads the diagonal splits and in those whose lanes leave the odd-sized grid (helpers).
  const auto texture = compile(
      "varying vec3 P;\n"
      "void main() { gl_FragColor = vec4(dFdx(P.x), dFdy(P.y), dFdx(P.y), 1.0); }\n");
  const vm::ParameterValues parameters(texture->executable());
  const int width = 63, height = 61;
  const AtlasImage atlas = bake_atlas(*texture, parameters, unit_quad(), options(width, height));
  for (int j = 0; j < height; ++j)
    for (int i = 0; i < width; ++i) {
      ASSERT_NEAR(atlas.image.at(i, j, 0), 1.0 / width, 1e-6) << i << "," << j;
      ASSERT_NEAR(atlas.image.at(i, j, 1), 1.0 / height, 1e-6) << i << "," << j;
      ASSERT_NEAR(atlas.image.at(i, j, 2), 0.0, 1e-6) << i << "," << j;
    }
  // A triangle alone: its border quads' helper lanes extrapolate the same plane.
  mesh::TriangleMesh half = unit_quad();
  half.triangles = {{0, 1, 3}};
  const AtlasImage part = bake_atlas(*texture, parameters, half, options(width, height));
  for (int j = 0; j < height; ++j)
    for (int i = 0; i < width; ++i) {
      if (!part.covered_samples[static_cast<std::size_t>(j * width + i)]) continue;
      ASSERT_NEAR(part.image.at(i, j, 0), 1.0 / width, 1e-6) << i << "," << j;
      ASSERT_NEAR(part.image.at(i, j, 1), 1.0 / height, 1e-6) << i << "," << j;
    }
}

TEST(Atlas, GutterFillsRingsAroundCoveredTexels) {
  // A square in the middle of the atlas, and one touching the left border.
  mesh::TriangleMesh m;
  for (const auto& [u0, v0, u1, v1] : {std::array{0.3f, 0.3f, 0.55f, 0.6f}, {0.0f, 0.8f, 0.1f, 0.95f}}) {
    const auto base = static_cast<std::uint32_t>(m.positions.size());
    for (const auto& [u, v] : {std::pair{u0, v0}, {u1, v0}, {u1, v1}, {u0, v1}}) {
      m.positions.push_back({{u, v, 0}});
      m.uv.push_back({{u, v}});
    }
    m.triangles.push_back({base, base + 1, base + 2});
    m.triangles.push_back({base, base + 2, base + 3});
  }
  const auto texture = compile("void main() { gl_FragColor = vec4(0.2, 0.4, 0.6, 1.0); }");
  const vm::ParameterValues parameters(texture->executable());
  const int size = 64, rings = 3;
  const AtlasImage atlas = bake_atlas(*texture, parameters, m, options(size, size, rings));
  // Rings of 8-neighbour dilation are the Chebyshev distance to the covered set.
  int filled = 0;
  for (int j = 0; j < size; ++j)
    for (int i = 0; i < size; ++i) {
      int distance = 1 << 30;
      for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x)
          if (atlas.covered_samples[static_cast<std::size_t>(y * size + x)])
            distance = std::min(distance, std::max(std::abs(x - i), std::abs(y - j)));
      if (distance <= rings) {
        EXPECT_NEAR(atlas.image.at(i, j, 0), 0.2f, 1e-6) << i << "," << j;
        EXPECT_NEAR(atlas.image.at(i, j, 2), 0.6f, 1e-6) << i << "," << j;
        EXPECT_NEAR(atlas.image.at(i, j, 3), 1.0f, 1e-6) << i << "," << j;
        if (distance > 0) ++filled;
      } else {
        for (int c = 0; c < 4; ++c) EXPECT_EQ(atlas.image.at(i, j, c), 0.0f) << i << "," << j;
      }
    }
  EXPECT_GT(filled, 100);
  // Without a gutter nothing but the covered texels has alpha.
  const AtlasImage bare = bake_atlas(*texture, parameters, m, options(size, size, 0));
  for (std::size_t t = 0; t < bare.covered_samples.size(); ++t)
    EXPECT_EQ(bare.image.pixels[t * 4 + 3], bare.covered_samples[t] ? 1.0f : 0.0f);
}

TEST(Atlas, GutterTakesTheMeanOfFilledNeighbours) {
  image::Image image(4, 1, 4);
  std::vector<std::uint16_t> covered = {1, 0, 0, 1};
  for (int c = 0; c < 4; ++c) {
    image.at(0, 0, c) = 1.0f;
    image.at(3, 0, c) = 0.5f;
  }
  EXPECT_EQ(fill_gutter(image, covered, 4), 2u);
  EXPECT_EQ(image.at(1, 0, 0), 1.0f);
  EXPECT_EQ(image.at(2, 0, 0), 0.5f);
  image::Image middle(3, 1, 4);
  covered = {1, 0, 1};
  middle.at(0, 0, 1) = 1.0f;
  EXPECT_EQ(fill_gutter(middle, covered, 1), 1u);
  EXPECT_EQ(middle.at(1, 0, 1), 0.5f);
}

TEST(Atlas, ThreadCountDoesNotChangeTheBits) {
  const auto texture = compile(kMarble);
  const vm::ParameterValues parameters(texture->executable());
  const mesh::TriangleMesh m = uv_sphere(40, 20);
  AtlasOptions o = options(130, 67, 4);
  o.spp = 2;
  o.threads = 1;
  const AtlasImage one = bake_atlas(*texture, parameters, m, o);
  for (int threads : {2, 3, 8}) {
    o.threads = threads;
    const AtlasImage many = bake_atlas(*texture, parameters, m, o);
    ASSERT_EQ(one.image.pixels.size(), many.image.pixels.size());
    EXPECT_EQ(std::memcmp(one.image.pixels.data(), many.image.pixels.data(),
                          one.image.pixels.size() * sizeof(float)),
              0)
        << threads << " threads";
    EXPECT_EQ(one.covered_samples, many.covered_samples);
  }
}

TEST(Atlas, ReusedImageGivesTheSameBitsAsAFreshOne) {
  const auto texture = compile(kMarble);
  const vm::ParameterValues parameters(texture->executable());
  AtlasOptions o = options(48, 40, 2);
  AtlasImage reused;
  bake_atlas_into(*texture, parameters, cube_cross(), o, reused);  // another layout first
  for (int spp : {1, 3}) {
    o.spp = spp;
    bake_atlas_into(*texture, parameters, uv_sphere(10, 6), o, reused);
    const AtlasImage fresh = bake_atlas(*texture, parameters, uv_sphere(10, 6), o);
    EXPECT_EQ(reused.image.pixels, fresh.image.pixels) << spp << " spp";
    EXPECT_EQ(reused.covered_samples, fresh.covered_samples) << spp << " spp";
    EXPECT_EQ(reused.covered_texels, fresh.covered_texels) << spp << " spp";
  }
}

TEST(Atlas, ReferenceExecutorGivesTheSameBits) {
  const auto texture = compile(
      "varying vec3 P;\nvarying vec3 N;\n"
      "void main() { float f = fwidth(noise(P * 8.0)); gl_FragColor = vec4(f, N.y, noise(P * 4.0), 1.0); }\n");
  const vm::ParameterValues parameters(texture->executable());
  const mesh::TriangleMesh m = uv_sphere(12, 6);
  AtlasOptions o = options(37, 21, 2);
  const AtlasImage batched = bake_atlas(*texture, parameters, m, o);
  o.reference = true;
  const AtlasImage reference = bake_atlas(*texture, parameters, m, o);
  EXPECT_EQ(std::memcmp(batched.image.pixels.data(), reference.image.pixels.data(),
                        batched.image.pixels.size() * sizeof(float)),
            0);
}

TEST(Atlas, VertexColoursAndNormalsReachTheTexture) {
  mesh::TriangleMesh m = unit_quad();
  m.colors = {{{1, 0, 0, 1}}, {{1, 0, 0, 1}}, {{0, 0, 1, 1}}, {{0, 0, 1, 1}}};  // red at v = 0
  const auto texture = compile(
      "varying vec4 Cd;\nvarying vec3 N;\nvarying vec3 I;\n"
      "void main() { gl_FragColor = vec4(Cd.r, Cd.b, N.z, -I.z); }\n");
  const vm::ParameterValues parameters(texture->executable());
  const AtlasImage atlas = bake_atlas(*texture, parameters, m, options(8, 8));
  for (int j = 0; j < 8; ++j) {
    const float v = static_cast<float>(texel_v(j, 8));
    EXPECT_NEAR(atlas.image.at(3, j, 0), 1.0f - v, 1e-6);
    EXPECT_NEAR(atlas.image.at(3, j, 1), v, 1e-6);
    EXPECT_EQ(atlas.image.at(3, j, 2), 1.0f);  // smooth normals of the flat quad: +z
    EXPECT_EQ(atlas.image.at(3, j, 3), 1.0f);  // I = -N
  }
}

TEST(Atlas, FieldsAreFilledPerBatch) {
  // A caller's field (here the triangle number, and P.x to check the points it is given)
  // reaches the texture by name.
  const auto texture = compile(
      "in float triangle_id;\nin float px;\n"
      "void main() { gl_FragColor = vec4(triangle_id, px, 0.0, 1.0); }\n");
  const vm::ParameterValues parameters(texture->executable());
  AtlasOptions o = options(32, 32);
  o.fields = {"triangle_id", "px"};
  o.fill_fields = [](const SurfaceBatch& points, std::span<float* const> planes) {
    for (std::size_t k = 0; k < points.count; ++k) {
      planes[0][k] = static_cast<float>(points.triangle[k]) + 10.0f;
      planes[1][k] = points.P[0][k];
    }
  };
  const AtlasImage atlas = bake_atlas(*texture, parameters, unit_quad(), o);
  EXPECT_EQ(atlas.image.at(30, 20, 0), 10.0f);  // below the diagonal: triangle 0
  EXPECT_EQ(atlas.image.at(1, 20, 0), 11.0f);
  EXPECT_NEAR(atlas.image.at(30, 20, 1), 30.5f / 32.0f, 1e-6f);
}

TEST(Atlas, BadMeshesAndOptionsAreUserErrors) {
  const auto texture = compile(kPositionTexture);
  const vm::ParameterValues parameters(texture->executable());
  const auto message = [&](const mesh::TriangleMesh& m, const AtlasOptions& o) -> std::string {
    try {
      bake_atlas(*texture, parameters, m, o, "box.obj");
    } catch (const UserError& e) {
      return e.what();
    }
    return "no error";
  };
  mesh::TriangleMesh no_uv = unit_quad();
  no_uv.uv.clear();
  EXPECT_EQ(message(no_uv, options(8, 8)).rfind("box.obj: the mesh has no texture coordinates (uv)", 0), 0u)
      << message(no_uv, options(8, 8));
  mesh::TriangleMesh nan_uv = unit_quad();
  nan_uv.uv[2][1] = std::nanf("");
  EXPECT_EQ(message(nan_uv, options(8, 8)), "box.obj: the uv of vertex 2, (1, nan), is not finite");
  mesh::TriangleMesh huge_uv = unit_quad();
  huge_uv.uv[1][0] = 1e9f;
  EXPECT_NE(message(huge_uv, options(8, 8)).find("out of range"), std::string::npos);
  mesh::TriangleMesh bad_index = unit_quad();
  bad_index.triangles[1][2] = 9;
  EXPECT_EQ(message(bad_index, options(8, 8)), "box.obj: triangle 1 refers to vertex 9, but the mesh has 4 vertices");
  EXPECT_EQ(message(unit_quad(), options(0, 8)), "size 0x8: width and height must be 1 to 65536");
  EXPECT_NE(message(unit_quad(), options(65536, 65536)).find("at most"), std::string::npos);
  AtlasOptions o = options(8, 8);
  o.spp = 65;
  EXPECT_EQ(message(unit_quad(), o), "spp 65: must be 1 to 64");
  o = options(8, 8, -1);
  EXPECT_EQ(message(unit_quad(), o), "gutter -1: must be 0 to 4096");
}

}  // namespace
}  // namespace proctex::texture
