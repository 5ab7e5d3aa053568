#include "proctex/glsl/noise_glsl.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "proctex/base/child_process.h"
#include "proctex/base/error.h"
#include "proctex/glsl/glsl_library.h"

namespace proctex::glsl {
namespace {

namespace fs = std::filesystem;

constexpr const char* kValidator = PROCTEX_GLSLANG_VALIDATOR;

const std::vector<ir::NoiseBasis> kBases = {
    ir::NoiseBasis::White,         ir::NoiseBasis::Value,   ir::NoiseBasis::ValueLinear,
    ir::NoiseBasis::Gradient,      ir::NoiseBasis::ValueGradient, ir::NoiseBasis::Simplex,
    ir::NoiseBasis::Cellular};
const std::vector<ir::NoiseFractal> kFractals = {ir::NoiseFractal::None, ir::NoiseFractal::Fbm,
                                                 ir::NoiseFractal::Turbulence, ir::NoiseFractal::Ridged,
                                                 ir::NoiseFractal::Hybrid};
const std::vector<ir::NoiseCellReturn> kCells = {ir::NoiseCellReturn::F1, ir::NoiseCellReturn::F2,
                                                 ir::NoiseCellReturn::F2MinusF1,
                                                 ir::NoiseCellReturn::CellId};
const std::vector<ir::NoiseMetric> kMetrics = {ir::NoiseMetric::Euclidean, ir::NoiseMetric::Manhattan,
                                               ir::NoiseMetric::Chebyshev};

bool supported(ir::NoiseBasis basis, int dims, bool periodic) {
  if (basis != ir::NoiseBasis::Simplex) return true;
  return dims >= 2 && !(periodic && dims == 4);
}

// Every site of one basis and dimension: fractal x gradient x periodic (x cell x metric).
std::vector<ir::NoiseSite> sites_for(ir::NoiseBasis basis, int dims) {
  std::vector<ir::NoiseSite> out;
  for (ir::NoiseFractal fractal : kFractals) {
    for (bool periodic : {false, true}) {
      if (!supported(basis, dims, periodic)) continue;
      for (bool gradient : {false, true}) {
        ir::NoiseSite site;
        site.basis = basis;
        site.fractal = fractal;
        site.dims = static_cast<std::uint8_t>(dims);
        site.periodic = periodic;
        site.gradient = gradient;
        if (basis != ir::NoiseBasis::Cellular) {
          out.push_back(site);
          continue;
        }
        for (ir::NoiseCellReturn cell : kCells) {
          for (ir::NoiseMetric metric : kMetrics) {
            site.cell = cell;
            site.metric = metric;
            out.push_back(site);
          }
        }
      }
    }
  }
  return out;
}

std::string vec_type(int d) { return d == 1 ? "float" : "vec" + std::to_string(d); }
std::string ivec_type(int d) { return d == 1 ? "int" : "ivec" + std::to_string(d); }
std::string first_components(int d, const std::string& x) {
  return d == 1 ? x + ".x" : d == 2 ? x + ".xy" : d == 3 ? x + ".xyz" : x;
}

// A fragment shader that calls each (site, seed)'s function with uniform config values, as the
// emitter will, and reads the gradient of the sites that have one.
// The header of a GLSL ES 3.00 shader; the library is also valid desktop GLSL 3.30.
constexpr const char* kEs300 = "#version 300 es\nprecision highp float;\nprecision highp int;\n";
constexpr const char* kGlsl330 = "#version 330\n";

std::string shader_for(const std::vector<std::pair<ir::NoiseSite, std::uint32_t>>& calls,
                       const char* header = kEs300) {
  Library library;
  std::string body;
  int index = 0;
  for (const auto& [site, seed] : calls) {
    const std::string name = add_noise_function(site, seed, library);
    const int d = site.dims;
    const std::string g = "g" + std::to_string(index++);
    body += "  " + vec_type(d) + " " + g + ";\n";
    body += "  acc += " + name + "(" + first_components(d, "p") +
            ", u_config[0], u_config[1], u_config[2], u_config[3], u_config[4], u_config[5], "
            "u_config[6], u_config[7], u_config[8], " +
            (site.periodic ? first_components(d, "u_period") : ivec_type(d) + "(0)") + ", " + g +
            ");\n";
    if (site.gradient) body += "  acc += " + (d == 1 ? g : g + ".x") + ";\n";
  }
  return std::string(header) + "\n" + library.text() +
         "\nuniform float u_config[9];\nuniform ivec4 u_period;\nuniform vec2 u_zw;\n"
         "out vec4 out_color;\n\nvoid main() {\n  vec4 p = vec4(gl_FragCoord.xy * 0.01, u_zw);\n"
         "  float acc = 0.0;\n" +
         body + "  out_color = vec4(acc);\n}\n";
}

struct Validation {
  bool ok = false;
  std::string messages;
  fs::path kept;  // the shader file, kept when it failed
};

// Runs glslangValidator on `shader` (a .frag file, so it is compiled as a fragment shader).
Validation validate(const std::string& shader) {
  static std::atomic<int> counter{0};
  const fs::path path = fs::temp_directory_path() /
                        ("proctex_noise_glsl_test_" + std::to_string(::getpid()) + "_" +
                         std::to_string(counter++) + ".frag");
  {
    std::ofstream out(path);
    out << shader;
  }
  const ChildOutcome outcome = run_program({kValidator, "-S", "frag", path.string()}, {}, 120);
  Validation v;
  v.ok = outcome.exited && outcome.exit_status == 0;
  v.messages = outcome.output + outcome.error_tail;
  if (v.ok) {
    fs::remove(path);
  } else {
    v.kept = path;
    v.messages += "\n(shader kept at " + path.string() + ")";
  }
  return v;
}

#define REQUIRE_VALIDATOR()                                                         \
  do {                                                                              \
    if (std::string(kValidator).empty()) GTEST_SKIP() << "glslangValidator not found"; \
  } while (0)

struct BasisDims {
  ir::NoiseBasis basis;
  int dims;
};

std::string basis_dims_name(const testing::TestParamInfo<BasisDims>& info) {
  static const char* names[] = {"White", "Value", "ValueLinear", "Gradient", "ValueGradient",
                                "Simplex", "Cellular"};
  return std::string(names[static_cast<int>(info.param.basis)]) + std::to_string(info.param.dims) + "D";
}

std::vector<BasisDims> all_basis_dims() {
  std::vector<BasisDims> out;
  for (ir::NoiseBasis basis : kBases) {
    for (int d = 1; d <= 4; ++d) {
      if (supported(basis, d, false)) out.push_back({basis, d});
    }
  }
  return out;
}

class NoiseGlslCompiles : public testing::TestWithParam<BasisDims> {};

// All sites of a basis and dimension, over two seeds, in one shader: glslang accepts it, and the
// definitions the sites share are emitted once (a duplicate would not compile).
TEST_P(NoiseGlslCompiles, EverySiteOfTheBasisInOneShader) {
  REQUIRE_VALIDATOR();
  std::vector<std::pair<ir::NoiseSite, std::uint32_t>> calls;
  for (const ir::NoiseSite& site : sites_for(GetParam().basis, GetParam().dims)) {
    calls.push_back({site, 0u});
    calls.push_back({site, 7u});
  }
  const Validation v = validate(shader_for(calls));
  EXPECT_TRUE(v.ok) << v.messages;
}

// The same as desktop GLSL 3.30 (the emitter's glsl330 target).
TEST_P(NoiseGlslCompiles, EverySiteOfTheBasisInOneGlsl330Shader) {
  REQUIRE_VALIDATOR();
  std::vector<std::pair<ir::NoiseSite, std::uint32_t>> calls;
  for (const ir::NoiseSite& site : sites_for(GetParam().basis, GetParam().dims)) calls.push_back({site, 1u});
  const Validation v = validate(shader_for(calls, kGlsl330));
  EXPECT_TRUE(v.ok) << v.messages;
}

// Each site alone: its function pulls in everything it uses (in the combined shader another
// site could have supplied a missing definition).
TEST_P(NoiseGlslCompiles, SlowEachSiteAlone) {
  REQUIRE_VALIDATOR();
  for (const ir::NoiseSite& site : sites_for(GetParam().basis, GetParam().dims)) {
    if (site.gradient) continue;  // the same function as without
    const Validation v = validate(shader_for({{site, 3u}}));
    Library library;
    EXPECT_TRUE(v.ok) << add_noise_function(site, 3u, library) << ":\n" << v.messages;
  }
}

// The check above is not vacuous: a shader with a call to an undefined function fails.
TEST(NoiseGlslValidator, RejectsABrokenShader) {
  REQUIRE_VALIDATOR();
  const Validation v = validate(std::string(kEs300) +
                                "out vec4 o;\nvoid main() { o = vec4(ptl_undefined(1.0)); }\n");
  EXPECT_FALSE(v.ok);
  EXPECT_NE(v.messages.find("ptl_undefined"), std::string::npos) << v.messages;
  fs::remove(v.kept);
}

INSTANTIATE_TEST_SUITE_P(AllBases, NoiseGlslCompiles, testing::ValuesIn(all_basis_dims()),
                         basis_dims_name);

ir::NoiseSite make_site(ir::NoiseBasis basis, int dims, ir::NoiseFractal fractal = ir::NoiseFractal::None,
                        bool periodic = false) {
  ir::NoiseSite site;
  site.basis = basis;
  site.dims = static_cast<std::uint8_t>(dims);
  site.fractal = fractal;
  site.periodic = periodic;
  return site;
}

TEST(NoiseGlsl, AGradientSitePullsInNoCellularSimplexOrValueCode) {
  Library library;
  ir::NoiseSite site = make_site(ir::NoiseBasis::Gradient, 2, ir::NoiseFractal::Fbm);
  site.gradient = true;
  const std::string name = add_noise_function(site, 0, library);
  EXPECT_EQ(name, "ptl_noise_gradient_fbm_2d_s0");
  const std::string text = library.text();
  EXPECT_NE(text.find("float ptl_noise_gradient_fbm_2d_s0(vec2 p, float octaves,"), std::string::npos);
  EXPECT_EQ(text.find("ptl_cellular"), std::string::npos);
  EXPECT_EQ(text.find("ptl_cell_search"), std::string::npos);
  EXPECT_EQ(text.find("ptl_CellSearch"), std::string::npos);
  EXPECT_EQ(text.find("ptl_distance_"), std::string::npos);
  EXPECT_EQ(text.find("ptl_feature"), std::string::npos);
  EXPECT_EQ(text.find("ptl_simplex"), std::string::npos);
  EXPECT_EQ(text.find("ptl_value_s0"), std::string::npos);  // gradient noise reads no value table
  EXPECT_EQ(text.find("ptl_octave_ridged"), std::string::npos);
  EXPECT_EQ(text.find("periodic("), std::string::npos);
  EXPECT_EQ(text.find("ptl_split_point_periodic"), std::string::npos);
  // Seed 0's permutation is Perlin's, and the warp's two seeds have theirs.
  EXPECT_NE(text.find("const int ptl_perm_s0[256] = int[256](\n    151, 160, 137, 91,"),
            std::string::npos);
  int perm_tables = 0;
  for (const std::string& n : library.names()) perm_tables += n.rfind("ptl_perm_s", 0) == 0 ? 1 : 0;
  EXPECT_EQ(perm_tables, 3);
}

TEST(NoiseGlsl, CellularPullsInOnlyTheTablesItReads) {
  Library library;
  ir::NoiseSite site = make_site(ir::NoiseBasis::Cellular, 2);
  add_noise_function(site, 5, library);
  EXPECT_TRUE(library.has("ptl_feature0_s5"));
  EXPECT_TRUE(library.has("ptl_feature1_s5"));
  EXPECT_FALSE(library.has("ptl_feature2_s5"));
  EXPECT_FALSE(library.has("ptl_value_s5"));  // F1 needs no cell id
  site.cell = ir::NoiseCellReturn::CellId;
  add_noise_function(site, 5, library);
  EXPECT_TRUE(library.has("ptl_value_s5"));
}

TEST(NoiseGlsl, TheSameSiteTwiceAddsNothing) {
  Library library;
  ir::NoiseSite site = make_site(ir::NoiseBasis::Simplex, 3, ir::NoiseFractal::Ridged, true);
  const std::string first = add_noise_function(site, 11, library);
  const std::size_t size = library.size();
  const std::string text = library.text();
  site.gradient = true;  // the same function serves a site with a gradient
  EXPECT_EQ(add_noise_function(site, 11, library), first);
  EXPECT_EQ(library.size(), size);
  EXPECT_EQ(library.text(), text);
  // Another seed shares the seed-independent helpers but gets its own tables and functions.
  const std::string other = add_noise_function(site, 12, library);
  EXPECT_NE(other, first);
  EXPECT_TRUE(library.has("ptl_perm_s12"));
  EXPECT_EQ(text.find("ptl_perm_s12"), std::string::npos);
}

TEST(NoiseGlsl, FloatTablesRoundTrip) {
  Library library;
  ir::NoiseSite site = make_site(ir::NoiseBasis::Value, 1);
  add_noise_function(site, 0, library);
  const std::string text = library.text();
  const std::size_t at = text.find("const float ptl_value_s0[256] = float[256](");
  ASSERT_NE(at, std::string::npos);
  // Every value is -1 + (2k + 1) / 256: exact in 9 digits, and printed with a decimal point.
  EXPECT_EQ(text.find("1,", at), text.find("1,", text.find(");", at)));
}

TEST(NoiseGlsl, UnsupportedSitesThrowUserError) {
  Library library;
  auto message = [&](const ir::NoiseSite& site) -> std::string {
    try {
      add_noise_function(site, 0, library);
    } catch (const UserError& e) {
      return e.what();
    }
    return "(no error)";
  };
  EXPECT_EQ(message(make_site(ir::NoiseBasis::Simplex, 1)),
            "GLSL noise: simplex noise needs 2 to 4 dimensions");
  EXPECT_EQ(message(make_site(ir::NoiseBasis::Simplex, 4, ir::NoiseFractal::Fbm, true)),
            "GLSL noise: periodic (tileable) simplex noise is 2D or 3D only");
  EXPECT_EQ(message(make_site(ir::NoiseBasis::Gradient, 5)), "GLSL noise: dims 5: must be 1, 2, 3 or 4");
  EXPECT_EQ(message(make_site(ir::NoiseBasis::Gradient, 0)), "GLSL noise: dims 0: must be 1, 2, 3 or 4");
  EXPECT_EQ(library.size(), 0u);  // nothing was added for them
}

TEST(GlslLibrary, AddsEachNameOnceInOrder) {
  Library library;
  EXPECT_TRUE(library.add("b", "float b() { return 1.0; }"));
  EXPECT_TRUE(library.add("a", "float a() { return b(); }\n"));
  EXPECT_FALSE(library.add("b", "something else"));
  EXPECT_TRUE(library.has("a"));
  EXPECT_FALSE(library.has("c"));
  EXPECT_EQ(library.text(), "float b() { return 1.0; }\n\nfloat a() { return b(); }\n");
  EXPECT_EQ(library.names(), (std::vector<std::string>{"b", "a"}));
}

}  // namespace
}  // namespace proctex::glsl
