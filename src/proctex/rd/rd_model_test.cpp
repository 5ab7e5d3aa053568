// Models, presets, starting states and colour maps.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "proctex/base/error.h"
#include "proctex/rd/colormap.h"
#include "proctex/rd/models.h"
#include "proctex/rd/rd_test_util.h"
#include "proctex/rd/solver.h"

namespace proctex::rd {
namespace {

using testing::error_of;

TEST(RdModel, ModelsByName) {
  for (const char* name : {"turing", "meinhardt", "gray-scott"})
    EXPECT_EQ(make_model(name)->name(), name);
  EXPECT_EQ(make_model("turing")->species(), (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(make_model("meinhardt")->species().size(), 5u);
  EXPECT_EQ(error_of([] { make_model("fitzhugh"); }),
            "--model fitzhugh: unknown model (known: turing, meinhardt, gray-scott, general)");
  EXPECT_EQ(error_of([] { make_model("general"); }),
            "--model general: give its reaction term as --reaction FILE.ptl");
}

TEST(RdModel, ParametersAndTheirErrors) {
  auto model = make_turing_model();
  EXPECT_FLOAT_EQ(model->get("s"), 0.0125f);
  EXPECT_FLOAT_EQ(model->get("Da"), 0.125f);
  EXPECT_FLOAT_EQ(model->get("Db"), 0.03125f);
  model->set("s", 0.05f);
  EXPECT_FLOAT_EQ(model->get("s"), 0.05f);
  const std::string message = error_of([&] { model->set("speed", 1.0f); });
  EXPECT_EQ(message.rfind("--param speed: the turing model has no parameter 'speed' (its "
                          "parameters: s, Da, Db, alpha, beta",
                          0),
            0u)
      << message;
}

TEST(RdModel, GrayScottPresets) {
  auto model = make_gray_scott_model();
  apply_preset(*model, "mitosis");
  EXPECT_FLOAT_EQ(model->get("F"), 0.0367f);
  EXPECT_FLOAT_EQ(model->get("k"), 0.0649f);
  const std::vector<std::string> expected = {"spots", "stripes", "mazes", "worms",
                                             "holes", "chaos",   "solitons", "mitosis"};
  std::vector<std::string> names;
  for (const Preset& p : presets("gray-scott")) names.push_back(p.name);
  EXPECT_EQ(names, expected);
  EXPECT_NE(error_of([&] { apply_preset(*model, "zebra"); })
                .find("--preset zebra: unknown preset for gray-scott (known: spots, stripes"),
            std::string::npos);
  auto turing = make_turing_model();
  EXPECT_EQ(error_of([&] { apply_preset(*turing, "spots"); }),
            "--preset spots: the turing model has no presets");
}

TEST(RdModel, TuringStartsAtFourWithRandomBeta) {
  auto model = make_turing_model();
  const Grid grid = model->initial_state(20, 10, {}, 1);
  for (float v : grid.planes[0]) EXPECT_EQ(v, 4.0f);
  for (float v : grid.planes[1]) EXPECT_EQ(v, 4.0f);
  const auto cells = model->cell_data(Domain::grid(20, 10), 9);
  ASSERT_EQ(cells.size(), 1u);
  const auto [lo, hi] = std::minmax_element(cells[0].begin(), cells[0].end());
  EXPECT_GE(*lo, 11.9f);
  EXPECT_LE(*hi, 12.1f);
  EXPECT_GT(*hi - *lo, 0.1f);  // it does vary
  EXPECT_EQ(model->cell_data(Domain::grid(20, 10), 9), cells);  // and the seed fixes it
}

TEST(RdModel, MeinhardtEquilibriumIsStationaryWithoutRandomness) {
  auto model = make_meinhardt_model();
  model->set("spread", 0.0f);
  Grid grid = model->initial_state(16, 16, {}, 1);
  EXPECT_FLOAT_EQ(grid.at(0, 3, 3), 0.75f);           // p2 / (2 p1)
  EXPECT_FLOAT_EQ(grid.at(2, 3, 3), 0.140625f);       // 2 rate a^3 / p2
  const Grid start = grid;
  SolverOptions options;
  options.steps = 200;
  simulate(*model, grid, options);
  for (std::size_t s = 0; s < 5; ++s)
    for (std::size_t i = 0; i < grid.cell_count(); ++i)
      EXPECT_NEAR(grid.planes[s][i], start.planes[s][i], 1e-5) << s;
}

TEST(RdModel, SpotAndImageStarts) {
  auto model = make_gray_scott_model();
  InitialState spot{InitialState::Kind::Spot, nullptr};
  const Grid grid = model->initial_state(40, 40, spot, 1);
  EXPECT_NEAR(grid.at(1, 20, 20), 0.25f, 0.01f);  // disturbed at the centre
  EXPECT_NEAR(grid.at(1, 2, 2), 0.0f, 1e-6f);      // and nowhere else
  image::Image picture(4, 4, 1, 0.0f);
  picture.at(3, 0) = 1.0f;  // top right
  InitialState from_image{InitialState::Kind::Image, &picture};
  const Grid g = model->initial_state(40, 40, from_image, 1);
  EXPECT_NEAR(g.at(1, 38, 1), 0.25f, 0.01f);
  EXPECT_NEAR(g.at(1, 1, 38), 0.0f, 1e-6f);
}

TEST(RdModel, GeneralModelSetsItsUniforms) {
  const std::string source =
      "in vec4 C;\nuniform float Rate = 0.0;\nuniform vec2 V;\n"
      "void main() { gl_FragColor = vec4(Rate * C.x + V.x, 0.0, 0.0, 0.0); }\n";
  auto model = make_general_model(texture::Texture::compile(source, "r.ptl").texture);
  model->set("count", 1.0f);
  EXPECT_EQ(model->species(), std::vector<std::string>{"a"});
  model->set("Rate", -0.5f);  // a program uniform
  model->set("noise", 0.0f);
  model->set("Da", 0.0f);
  Grid grid = model->initial_state(8, 8, {}, 1);
  SolverOptions options;
  options.steps = 10;
  simulate(*model, grid, options);
  EXPECT_NEAR(grid.at(0, 4, 4), std::pow(0.5f, 10.0f), 1e-6f);  // a' = a - 0.5 a, 10 times
  EXPECT_NE(error_of([&] { model->set("V", 1.0f); }).find("the uniform is a vec2"),
            std::string::npos);
  EXPECT_NE(error_of([&] { model->set("count", 5.0f); }).find("1 to 4 chemicals"),
            std::string::npos);
}

TEST(RdModel, Colormaps) {
  EXPECT_EQ(colormap_names().front(), "grey");
  const Colormap grey = parse_colormap("grey");
  const image::Image img = apply_colormap({0.0f, 5.0f, 10.0f}, 3, 1, grey, 0.0f, 10.0f);
  EXPECT_FLOAT_EQ(img.at(0, 0, 0), 0.0f);
  EXPECT_FLOAT_EQ(img.at(1, 0, 1), 0.5f);
  EXPECT_FLOAT_EQ(img.at(2, 0, 2), 1.0f);
  const Colormap custom = parse_colormap("#ff0000,00ff00,0000ff");
  ASSERT_EQ(custom.stops.size(), 3u);
  const image::Image c = apply_colormap({0.5f}, 1, 1, custom, 0.0f, 1.0f);
  EXPECT_FLOAT_EQ(c.at(0, 0, 1), 1.0f);  // the middle stop
  EXPECT_FLOAT_EQ(apply_colormap({3.0f}, 1, 1, grey, 3.0f, 3.0f).at(0, 0, 0), 0.5f);
  EXPECT_NE(error_of([] { parse_colormap("ff0000,blue"); })
                .find("--colormap ff0000,blue: 'blue' is neither a colour map"),
            std::string::npos);
  // The default range leaves out the extreme half percent at each end.
  std::vector<float> values(1000);
  for (std::size_t i = 0; i < values.size(); ++i) values[i] = static_cast<float>(i);
  values[500] = 1e6f;
  const auto range = value_range(values);
  EXPECT_FLOAT_EQ(range[0], 4.0f);
  EXPECT_FLOAT_EQ(range[1], 996.0f);  // sorted index 995 (500 moved to the end)
  EXPECT_EQ(error_of([] { parse_colormap("ff0000"); }),
            "--colormap ff0000: give at least two colours");
}

}  // namespace
}  // namespace proctex::rd
