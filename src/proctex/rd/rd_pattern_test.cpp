// The patterns the models make, measured: the Turing model's wavelength against linear
// stability and its scaling with D / s, Gray-Scott's pattern classes by connected components,
// the direction of stripes under anisotropic diffusion, spot sizes under a diffusion map, and
// the PTL reaction term against the built-in Gray-Scott kernel. The measuring tools are in
// rd_pattern_analysis.h; each test prints what it measured, so that a failure can be read off
// the numbers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "proctex/rd/builtin_models.h"
#include "proctex/rd/models.h"
#include "proctex/rd/rd_pattern_analysis.h"
#include "proctex/rd/ptl_model.h"
#include "proctex/rd/solver.h"
#include "proctex/texture/texture.h"

namespace proctex::rd {
namespace {

using namespace testing;  // the measuring tools of rd_pattern_analysis.h

// Solver options for these small grids: one thread. The results do not depend on the thread
// count (solver.h); on 128 x 128 cells two threads were no faster than one on the 2-core
// machine these were written on, and one keeps the timing steady when ctest runs test binaries
// side by side.
SolverOptions one_thread() {
  SolverOptions options;
  options.threads = 1;
  return options;
}

// ---------------------------------------------------------------------------------------------
// The Turing model's linear stability

// The squared wave number q of the fastest-growing mode. At the equilibrium b = alpha - beta,
// a = alpha / b (a = b = 4 for Turk's alpha = 16, beta = 12) the reaction's Jacobian is
// s [[-b, -a], [b, a - 1]] (s [[-4, -4], [4, 3]]); a mode whose Laplacian eigenvalue is -q
// grows when det(q) = Da Db q^2 + (b Db - (a - 1) Da) s q + b s^2 < 0, fastest at
// q* = ((a - 1) Da - b Db) s / (2 Da Db), = (3 Da - 4 Db) s / (2 Da Db) at a = b = 4.
// (At Turk's defaults det(q*) is exactly 0: the uniform state is marginally stable, and the
// spots grow from the cells whose random beta lies above 12.)
double turing_fastest_q(const Model& model) {
  const double s = model.get("s"), da = model.get("Da"), db = model.get("Db");
  const double b = model.get("alpha") - model.get("beta"), a = model.get("alpha") / b;
  return ((a - 1.0) * da - b * db) * s / (2.0 * da * db);
}

// The wavelength, in cells, of Laplacian eigenvalue -q: 2 pi / sqrt(q) in the continuum. The
// solver's 5-point Laplacian has the eigenvalue -4 sin^2(k h / 2) / h^2 for wave number k
// along an axis, which gives a wavelength 1.7% shorter at 10 cells and 7% shorter at 5.
double continuum_wavelength(double q, double h) {
  return 2.0 * std::numbers::pi / std::sqrt(q) / h;
}
double grid_wavelength(double q, double h) {
  return 2.0 * std::numbers::pi / (2.0 * std::asin(h * std::sqrt(q) / 2.0));
}

// Steps for the Turing pattern to settle: its growth rate scales with s, and the measured
// wavelength is within 0.5% of its value after 250 / s steps by 50 / s of simulated time;
// this takes twice that (as the model's default_steps does).
int turing_steps(const Model& model, float dt) {
  return static_cast<int>(std::lround(100.0 / (model.get("s") * dt)));
}

// The Turing model's dominant wavelength of b on an n x n periodic grid, with reaction speed s
// and Turk's diffusion rates times d_scale.
double turing_wavelength(float s, float d_scale, float dt, int n) {
  std::unique_ptr<Model> model = make_turing_model();
  model->set("s", s);
  model->set("Da", model->get("Da") * d_scale);
  model->set("Db", model->get("Db") * d_scale);
  Grid grid = model->initial_state(n, n, {}, 1);
  SolverOptions options = one_thread();
  options.dt = dt;
  options.steps = turing_steps(*model, dt);
  simulate(*model, grid, options);
  const std::vector<float>& b = grid.planes[static_cast<std::size_t>(grid.find("b"))];
  EXPECT_GT(value_range(b), 1.0f) << "no pattern formed at s = " << s;
  const double wavelength = dominant_wavelength(b, n);
  std::printf("  turing s=%g D x%g dt=%g (%d steps): wavelength %.3f cells\n", s, d_scale, dt,
              options.steps, wavelength);
  return wavelength;
}

// ---------------------------------------------------------------------------------------------
// 0. The measuring tools on patterns whose answers are known.

TEST(RdPatternTools, SpectrumOfAPlaneWave) {
  // cos(2 pi (3 x + 5 row) / 128): wave vector (3, -5) / 128 with y up (rows count down), so
  // the wavelength is 128 / sqrt(34) and the crests rise to the right as the image is viewed.
  const int n = 128;
  std::vector<float> plane(static_cast<std::size_t>(n * n));
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x)
      plane[static_cast<std::size_t>(y * n + x)] =
          static_cast<float>(std::cos(2.0 * std::numbers::pi * (3 * x + 5 * y) / n));
  EXPECT_NEAR(dominant_wavelength(plane, n), n / std::sqrt(34.0), 0.05);
  const Orientation o = spectral_orientation(plane, n, n);
  EXPECT_NEAR(o.wave_angle, std::atan2(-5.0, 3.0) * 180.0 / std::numbers::pi, 0.01);
  EXPECT_NEAR(o.coherence, 1.0, 1e-6);
  EXPECT_NEAR(o.x_share, 9.0 / 34.0, 1e-6);
}

TEST(RdPatternTools, ComponentsWrapAroundTheEdges) {
  const int n = 64;
  std::vector<bool> mask(static_cast<std::size_t>(n * n), false);
  auto set = [&](int x, int y) {
    mask[static_cast<std::size_t>(((y + n) % n) * n + (x + n) % n)] = true;
  };
  for (int y = -5; y <= 5; ++y)  // a disc of radius 5 centred on the corner: one spot
    for (int x = -5; x <= 5; ++x)
      if (x * x + y * y <= 25) set(x, y);
  for (int x = 0; x < n; ++x)  // a band 3 rows high around the torus
    for (int y = 30; y < 33; ++y) set(x, y);
  for (int y = 10; y < 13; ++y)  // a 3 x 3 square
    for (int x = 20; x < 23; ++x) set(x, y);
  std::vector<Component> cs = components(mask, n, n);
  ASSERT_EQ(cs.size(), 3u);
  std::sort(cs.begin(), cs.end(),
            [](const Component& a, const Component& b) { return a.area < b.area; });
  EXPECT_EQ(cs[0].area, 9);
  EXPECT_EQ(cs[0].perimeter, 12);
  EXPECT_TRUE(cs[0].compact());
  EXPECT_EQ(cs[1].area, 81);  // the lattice points of the disc
  EXPECT_EQ(cs[1].span_x, 11);
  EXPECT_EQ(cs[1].span_y, 11);
  EXPECT_FALSE(cs[1].wraps);
  EXPECT_TRUE(cs[1].compact());
  EXPECT_NEAR(std::min(cs[1].cx, n - cs[1].cx), 0.0, 1e-9);
  EXPECT_EQ(cs[2].area, 3 * n);
  EXPECT_TRUE(cs[2].wraps);
  EXPECT_TRUE(cs[2].elongated());
  EXPECT_FALSE(cs[2].compact());
}

// 1. The Turing model's spots have the wavelength of its fastest-growing linear mode.

TEST(RdPattern, TuringSpotsHaveTheLinearStabilityWavelength) {
  std::unique_ptr<Model> model = make_turing_model();  // s = 0.0125, Da = 0.125, Db = 0.03125
  const int n = 128;
  Grid grid = model->initial_state(n, n, {}, 1);
  SolverOptions options = one_thread();
  options.steps = turing_steps(*model, options.dt);
  simulate(*model, grid, options);
  const std::vector<float>& b = grid.planes[static_cast<std::size_t>(grid.find("b"))];
  ASSERT_GT(value_range(b), 1.0f) << "no pattern formed";

  const double measured = dominant_wavelength(b, n);
  const double q = turing_fastest_q(*model);
  // The prediction uses the grid's own Laplacian (grid_wavelength); the continuum value is
  // printed for comparison.
  const double predicted = grid_wavelength(q, model->spacing());
  std::printf("  wavelength %.3f cells; linear stability: %.3f on the grid, %.3f continuum\n",
              measured, predicted, continuum_wavelength(q, model->spacing()));
  EXPECT_NEAR(measured / predicted, 1.0, 0.15);
}

// 2. The spacing scales as sqrt(D / s): four times D / s, by a smaller s or a larger D, doubles
// it. The base case is s = 0.025 (wavelength about 6.6 cells) rather than Turk's 0.05 (4.3
// cells), where the grid's Laplacian already shortens the wavelength by 7%.
TEST(RdPattern, TuringSpotSpacingScalesAsSqrtOfDOverS) {
  const int n = 128;
  const double base = turing_wavelength(0.025f, 1.0f, 1.0f, n);
  const double slower = turing_wavelength(0.00625f, 1.0f, 1.0f, n);
  // Da = 0.5 puts the diffusion limit at dt = 0.5, which the solver takes as two sub-steps of
  // exactly 0.5; there the grid's checkerboard mode of a is only neutral for diffusion, and
  // the reaction's damping of a (-s b) tips it into growth: the run blows up. So dt = 0.4.
  const double wider = turing_wavelength(0.025f, 4.0f, 0.4f, n);
  std::printf("  ratios: s / 4: %.3f, D x 4: %.3f (sqrt(4) = 2)\n", slower / base, wider / base);
  EXPECT_NEAR(slower / base, 2.0, 0.3);
  EXPECT_NEAR(wider / base, 2.0, 0.3);
}

// ---------------------------------------------------------------------------------------------
// 3. Gray-Scott presets give their pattern classes. Each runs Pearson's start (10 x 10 squares
// at random places) for the model's 10000 steps on 128 x 128 cells and thresholds v at the
// middle of its range.

enum class PatternClass { Spots, Stripes, Maze, Worms, Holes };

struct PresetCase {
  const char* preset;
  PatternClass expected;
  std::uint64_t seed;
};

class RdGrayScottPreset : public ::testing::TestWithParam<PresetCase> {};

TEST_P(RdGrayScottPreset, GivesItsClass) {
  const PresetCase& param = GetParam();
  std::unique_ptr<Model> model = make_gray_scott_model();
  apply_preset(*model, param.preset);
  const int n = 128;
  Grid grid = model->initial_state(n, n, {}, param.seed);
  SolverOptions options = one_thread();
  options.steps = model->default_steps(Domain::grid(n, n));
  simulate(*model, grid, options);
  const std::vector<float>& v = grid.planes[static_cast<std::size_t>(grid.find("v"))];
  ASSERT_GT(value_range(v), 0.1f) << "no pattern: the start died out or filled the grid";

  const Shapes high = shapes(threshold(v, true), n, n);
  const Shapes low = shapes(threshold(v, false), n, n);
  std::printf("  %s (seed %d): v high: %s\n  %*s v low:  %s\n", param.preset,
              static_cast<int>(param.seed), describe(high).c_str(),
              static_cast<int>(std::string(param.preset).size() + 9), "", describe(low).c_str());
  const std::string details = "v high: " + describe(high) + "\nv low: " + describe(low);
  switch (param.expected) {
    case PatternClass::Spots:
      EXPECT_TRUE(is_spots(high, low)) << details;
      break;
    case PatternClass::Holes:
      // The complement of spots: round holes of low v in a connected field of high v.
      EXPECT_TRUE(is_spots(low, high)) << details;
      break;
    case PatternClass::Stripes:
      // Separate stripes: most of the high-v area in long components, several of them, none
      // reaching across the grid.
      EXPECT_GE(high.elongated_share, 0.7) << details;
      EXPECT_GE(high.count, 5) << details;
      EXPECT_LT(high.spanning_share, 0.5) << details;
      EXPECT_LT(high.largest_share, 0.5) << details;
      break;
    case PatternClass::Maze:
      // A labyrinth: a handful of long components, most of the area in ones that wrap around
      // the grid or reach across it.
      EXPECT_GE(high.elongated_share, 0.9) << details;
      EXPECT_LE(high.count, 5) << details;
      EXPECT_GE(high.spanning_share, 0.5) << details;
      break;
    case PatternClass::Worms:
      // Separate worms among a few spots: many components, at least half of the area in long
      // ones, none of them dominating.
      EXPECT_GE(high.count, 10) << details;
      EXPECT_GE(high.elongated_share, 0.5) << details;
      EXPECT_LT(high.largest_share, 0.3) << details;
      EXPECT_EQ(high.spanning_share, 0.0) << details;
      break;
  }
}

// clang-format off
INSTANTIATE_TEST_SUITE_P(
    RdPattern, RdGrayScottPreset,
    ::testing::Values(PresetCase{"spots", PatternClass::Spots, 1},
                      PresetCase{"spots", PatternClass::Spots, 2},
                      PresetCase{"spots", PatternClass::Spots, 3},
                      PresetCase{"solitons", PatternClass::Spots, 1},
                      PresetCase{"solitons", PatternClass::Spots, 2},
                      PresetCase{"mitosis", PatternClass::Spots, 1},
                      PresetCase{"mitosis", PatternClass::Spots, 2},
                      PresetCase{"stripes", PatternClass::Stripes, 1},
                      PresetCase{"stripes", PatternClass::Stripes, 2},
                      PresetCase{"stripes", PatternClass::Stripes, 3},
                      PresetCase{"mazes", PatternClass::Maze, 1},
                      PresetCase{"mazes", PatternClass::Maze, 2},
                      PresetCase{"mazes", PatternClass::Maze, 3},
                      PresetCase{"worms", PatternClass::Worms, 1},
                      PresetCase{"worms", PatternClass::Worms, 2},
                      PresetCase{"worms", PatternClass::Worms, 3},
                      PresetCase{"holes", PatternClass::Holes, 1},
                      PresetCase{"holes", PatternClass::Holes, 2},
                      PresetCase{"holes", PatternClass::Holes, 3}),
    [](const ::testing::TestParamInfo<PresetCase>& test) {
      return std::string(test.param.preset) + "_seed" + std::to_string(test.param.seed);
    });
// clang-format on

// ---------------------------------------------------------------------------------------------
// 4. Anisotropy. Found by running these cases: with the same anisotropy for every species,
// stripes run along the axis of faster diffusion: ax > ay at angle 0 gives horizontal stripes
// (wave vectors along y), and at angle 45 stripes that rise to the right as the image is
// viewed. The pattern is, in the continuum, the isotropic one stretched along the fast axis;
// on the grid, stripes along a grid axis line up much more strongly than that stretch alone
// would make them (x share 0.06 against 0.2). At 45 degrees the maze lines up only weakly
// (coherence 0.03 to 0.36 over five seeds), so the rotated case is measured on Turing's spots,
// which stretch reliably (coherence 0.30 to 0.32, within 2 degrees). The same holds
// for anisotropy of Gray-Scott's activator v alone, which aligns stripes almost perfectly at any
// angle; anisotropy of the inhibitor u alone does the opposite: stripes run across the fast axis.

// Runs Gray-Scott's maze preset with the given anisotropy per species and measures v.
Orientation gray_scott_orientation(const std::vector<Anisotropy>& anisotropy, int steps) {
  std::unique_ptr<Model> model = make_gray_scott_model();
  apply_preset(*model, "mazes");
  const int n = 128;
  Grid grid = model->initial_state(n, n, {}, 1);
  SolverOptions options = one_thread();
  options.steps = steps;
  options.anisotropy = anisotropy;
  simulate(*model, grid, options);
  const std::vector<float>& v = grid.planes[static_cast<std::size_t>(grid.find("v"))];
  EXPECT_GT(value_range(v), 0.1f) << "no pattern";
  return spectral_orientation(v, n, n);
}

void print(const char* what, const Orientation& o) {
  std::printf("  %s: wave vectors at %.1f degrees, coherence %.3f, x share %.3f\n", what,
              o.wave_angle, o.coherence, o.x_share);
}

TEST(RdPattern, AnisotropyOnEverySpeciesRunsStripesAlongTheFastAxis) {
  const Anisotropy fast_x{1.0f, 0.25f, 0.0f}, fast_y{0.25f, 1.0f, 0.0f};
  const Orientation along_x = gray_scott_orientation({fast_x, fast_x}, 8000);
  const Orientation along_y = gray_scott_orientation({fast_y, fast_y}, 8000);
  const Orientation isotropic = gray_scott_orientation({}, 8000);
  print("mazes, ax=1 ay=0.25", along_x);
  print("mazes, ax=0.25 ay=1", along_y);
  print("mazes, isotropic", isotropic);
  // Horizontal stripes: the power lies along ky.
  EXPECT_LT(along_x.x_share, 0.2);
  EXPECT_GT(along_x.coherence, 0.6);
  EXPECT_LT(angle_difference(along_x.wave_angle, 90.0), 10.0);
  // Swapped: vertical stripes.
  EXPECT_GT(along_y.x_share, 0.8);
  EXPECT_GT(along_y.coherence, 0.6);
  EXPECT_LT(angle_difference(along_y.wave_angle, 0.0), 10.0);
  // Without anisotropy the labyrinth has no direction.
  EXPECT_LT(isotropic.coherence, 0.25);
}

TEST(RdPattern, AnisotropyOnEverySpeciesTurnsWithItsAngle) {
  // Turing's spots stretch along the fast axis; at 45 degrees (counter-clockwise from x, as
  // the image is viewed) they lie along the diagonal that rises to the right, so their wave
  // vectors point along -45 degrees; at 135 degrees the mirror image.
  for (const float angle : {45.0f, 135.0f}) {
    std::unique_ptr<Model> model = make_turing_model();
    const int n = 128;
    Grid grid = model->initial_state(n, n, {}, 1);
    SolverOptions options = one_thread();
    options.steps = turing_steps(*model, options.dt);
    const Anisotropy a{1.0f, 0.25f, angle};
    options.anisotropy = {a, a};
    simulate(*model, grid, options);
    const Orientation o =
        spectral_orientation(grid.planes[static_cast<std::size_t>(grid.find("b"))], n, n);
    const std::string what = "turing, ax=1 ay=0.25 at " + std::to_string(static_cast<int>(angle));
    print(what.c_str(), o);
    EXPECT_LT(angle_difference(o.wave_angle, angle - 90.0), 10.0) << what;
    EXPECT_GT(o.coherence, 0.15) << what;
  }
}

TEST(RdPattern, AnisotropyOfOneSpeciesAlignsStripes) {
  const Anisotropy none{};
  // The activator v diffusing faster along the rotated x axis: stripes along that axis.
  for (const float angle : {0.0f, 45.0f, 135.0f}) {
    const Orientation o = gray_scott_orientation({none, Anisotropy{1.0f, 0.25f, angle}}, 5000);
    const std::string what =
        "mazes, v only, ax=1 ay=0.25 at " + std::to_string(static_cast<int>(angle));
    print(what.c_str(), o);
    EXPECT_LT(angle_difference(o.wave_angle, angle - 90.0), 5.0) << what;
    EXPECT_GT(o.coherence, 0.9) << what;
  }
  // The inhibitor u diffusing faster along x: stripes across it, along y.
  const Orientation across = gray_scott_orientation({Anisotropy{1.0f, 0.25f, 0.0f}, none}, 5000);
  print("mazes, u only, ax=1 ay=0.25", across);
  EXPECT_LT(angle_difference(across.wave_angle, 0.0), 5.0);
  EXPECT_GT(across.coherence, 0.9);
}

// ---------------------------------------------------------------------------------------------
// 5. A diffusion map: spots are larger and further apart where diffusion is faster. Scale 0.5
// on the left half and 2 on the right: the wavelength goes as sqrt(D), so the right half's
// spacing should be sqrt(4) = 2 times the left's, and it holds a quarter as many spots.

TEST(RdPattern, DiffusionMapSpacesSpotsBySqrtOfTheScale) {
  std::unique_ptr<Model> model = make_turing_model();
  const int n = 128;
  Grid grid = model->initial_state(n, n, {}, 1);
  SolverOptions options = one_thread();
  // Scale 2 makes Da 0.25, for which dt = 1 is exactly the diffusion limit, where the
  // checkerboard mode grows (see above) and the pattern is destroyed; 0.8 is safely under it.
  options.dt = 0.8f;
  options.steps = turing_steps(*model, options.dt);
  options.diffusion_scale.resize(grid.cell_count());
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) options.diffusion_scale[grid.index(x, y)] = x < n / 2 ? 0.5f : 2.0f;
  simulate(*model, grid, options);
  const std::vector<float>& b = grid.planes[static_cast<std::size_t>(grid.find("b"))];
  ASSERT_GT(value_range(b), 1.0f) << "no pattern formed";

  // Spots are low b. Count those whose centre lies in each half, away from the two borders
  // between the halves (x = 0 and x = n / 2, the grid being periodic).
  const double margin = 6.0;
  int left = 0, right = 0;
  for (const Component& c : components(threshold(b, false), n, n)) {
    if (c.cx > margin && c.cx < n / 2 - margin) ++left;
    if (c.cx > n / 2 + margin && c.cx < n - margin) ++right;
  }
  ASSERT_GT(right, 0);
  // Equal areas: the spacing goes as 1 / sqrt(spots per area).
  const double ratio = std::sqrt(static_cast<double>(left) / right);
  std::printf(
      "  spots: %d on the left (scale 0.5), %d on the right (scale 2): spacing ratio %.3f\n", left,
      right, ratio);
  EXPECT_GT(ratio, 1.4);
  EXPECT_LT(ratio, 2.8);
}

// ---------------------------------------------------------------------------------------------
// 6. The general model with Gray-Scott's reaction written in PTL follows the built-in model.

TEST(RdPattern, PtlGrayScottMatchesTheBuiltInModel) {
  const char* source =
      "in vec4 C;\n"
      "uniform float F = 0.035;\n"
      "uniform float k = 0.065;\n"
      "void main() {\n"
      "  float u = C.x, v = C.y;\n"
      "  float uvv = u * v * v;\n"
      "  gl_FragColor = vec4(-uvv + F * (1.0 - u), uvv - (F + k) * v, 0.0, 0.0);\n"
      "}\n";
  const texture::CompileResult compiled = texture::Texture::compile(source, "gs.ptl");
  ASSERT_TRUE(compiled.texture) << compiled.formatted();
  std::unique_ptr<Model> general = make_general_model(compiled.texture);
  general->set("Da", 2e-5f);
  general->set("Db", 1e-5f);
  general->set("ba", 0.0f);
  general->set("bb", 0.0f);
  general->set("h", 2.5f / 256.0f);

  // The uniforms' defaults, then the maze preset's values set through --param's path on both.
  for (const bool mazes : {false, true}) {
    std::unique_ptr<Model> builtin = make_gray_scott_model();  // F = 0.035, k = 0.065
    if (mazes) {
      apply_preset(*builtin, "mazes");
      general->set("F", builtin->get("F"));
      general->set("k", builtin->get("k"));
    }
    const int n = 128;
    Grid expected = builtin->initial_state(n, n, {}, 1);
    Grid actual = general->initial_state(n, n, {}, 1);
    ASSERT_EQ(actual.planes.size(), 2u);
    actual.planes = expected.planes;
    const Grid start = expected;

    SolverOptions options = one_thread();
    options.steps = 500;
    simulate(*builtin, expected, options);
    simulate(*general, actual, options);
    float worst = 0.0f, moved = 0.0f;
    for (std::size_t s = 0; s < 2; ++s)
      for (std::size_t i = 0; i < expected.cell_count(); ++i) {
        worst = std::max(worst, std::abs(actual.planes[s][i] - expected.planes[s][i]));
        moved = std::max(moved, std::abs(expected.planes[s][i] - start.planes[s][i]));
      }
    std::printf(
        "  F=%g k=%g, after 500 steps: max |PTL - built-in| = %.3g (the built-in moved "
        "by up to %.3g)\n",
        builtin->get("F"), builtin->get("k"), worst, moved);
    EXPECT_GT(moved, 0.05f) << "the reaction did nothing, so the comparison shows nothing";
    EXPECT_LT(worst, 1e-4f);
  }
}

}  // namespace
}  // namespace proctex::rd
