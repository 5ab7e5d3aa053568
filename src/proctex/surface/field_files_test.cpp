#include "proctex/surface/field_files.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "proctex/base/error.h"

namespace proctex::surface {
namespace {

// Four points on a unit square with an 8-bit colour and two float properties, as an ASCII PLY.
class FieldFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = std::filesystem::temp_directory_path() / "proctex_field_files_test.ply";
    std::ofstream(path_) << "ply\nformat ascii 1.0\nelement vertex 4\n"
                            "property float x\nproperty float y\nproperty float z\n"
                            "property uchar red\nproperty uchar green\nproperty uchar blue\n"
                            "property float a\nproperty float b\nend_header\n"
                            "0 0 0 255 0 51 1 10\n1 0 0 255 0 51 1 10\n0 1 0 255 0 51 1 10\n1 1 0 255 0 51 1 10\n";
  }
  void TearDown() override { std::filesystem::remove(path_); }

  FieldRequest request(const std::string& input, const std::string& property) const {
    return {input, path_.string(), property, ""};
  }
  // The bound fields' values at the square's middle.
  static std::vector<float> at_middle(const std::vector<BoundField>& fields) {
    const float x = 0.5f, y = 0.5f, z = 0.0f;
    const float* const p[3] = {&x, &y, &z};
    std::vector<float> out;
    for (const BoundField& f : fields) {
      float v = -1.0f;
      f.sample(1, p, nullptr, &v);
      out.push_back(v);
    }
    return out;
  }
  std::string error(const std::vector<FieldRequest>& requests, const std::vector<std::string>& inputs) const {
    try {
      load_fields(requests, inputs);
    } catch (const UserError& e) {
      return e.what();
    }
    return "";
  }

  std::filesystem::path path_;
};

// 8-bit colours are sRGB-encoded: 51 / 255 = 0.2 is (0.2 + 0.055)^2.4 / 1.055^2.4 in linear light.
TEST_F(FieldFiles, TheVertexColourFillsAVectorFieldInLinearLight) {
  const std::vector<std::string> inputs{"color.x", "color.y", "color.z"};
  const auto fields = load_fields({request("color", "color")}, inputs);
  ASSERT_EQ(fields.size(), 3u);
  EXPECT_EQ(fields[0].input, "color.x");
  EXPECT_EQ(fields[2].input, "color.z");
  const std::vector<float> v = at_middle(fields);
  EXPECT_FLOAT_EQ(v[0], 1.0f);
  EXPECT_FLOAT_EQ(v[1], 0.0f);
  EXPECT_NEAR(v[2], 0.0331048f, 1e-6f);
  EXPECT_EQ(missing_field(fields, inputs), "");
}

TEST_F(FieldFiles, NamedPropertiesFillAVectorFieldAsTheyAre) {
  const auto fields = load_fields({request("w", "b,a,red")}, {"w.x", "w.y", "w.z", "q"});
  EXPECT_EQ(at_middle(fields), (std::vector<float>{10.0f, 1.0f, 255.0f}));
  EXPECT_EQ(missing_field(fields, {"w.x", "w.y", "w.z", "q"}), "q");
  // A component alone, and a float field.
  const auto one = load_fields({request("w.y", "a"), request("q", "b")}, {"w.x", "w.y", "q"});
  EXPECT_EQ(at_middle(one), (std::vector<float>{1.0f, 10.0f}));
  EXPECT_EQ(missing_field(one, {"w.x", "w.y", "q"}), "w");  // by its declared name
}

TEST_F(FieldFiles, WrongRequestsAreClearErrors) {
  const std::string f = "--field " + path_.string();
  const std::vector<std::string> colour{"color.x", "color.y", "color.z"};
  EXPECT_EQ(error({request("color", "a,b")}, colour),
            f + ":a,b: the surface field 'color' has 3 components, but 2 properties are given (give "
                "CELLS.ply:a,b,... or CELLS.ply:color)");
  EXPECT_EQ(error({request("b", "a,b")}, {"b"}),
            f + ":a,b: the surface field 'b' has 1 component, but 2 properties are given (give one property)");
  EXPECT_EQ(error({request("color", "red,green,blue2")}, colour),
            f + ":red,green,blue2: " + path_.string() +
                " has no vertex property 'blue2' (it has red, green, blue, a, b)");
  EXPECT_EQ(error({request("colour", "color")}, colour),
            f + ":color: the texture has no surface field input 'colour' (declare `in float colour;` or "
                "`in vec3 colour;`)");
  EXPECT_EQ(error({request("color", "color"), request("color.y", "a")}, colour),
            f + ":a: the surface field 'color' is given twice");
  // A float field called color reads a property of that name, not the vertex colour.
  EXPECT_EQ(error({request("color", "color")}, {"color"}),
            f + ":color: " + path_.string() + " has no vertex property 'color' (it has red, green, blue, a, b)");
}

}  // namespace
}  // namespace proctex::surface
