// Surface fields through the facade: a texture lists its fields, and point evaluation passes
// their values by name (a missing one reads 0, a malformed list is a UserError).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "proctex/base/error.h"
#include "proctex/texture/points.h"
#include "proctex/texture/texture.h"

namespace proctex::texture {
namespace {

std::shared_ptr<const Texture> compile(const std::string& source) {
  const CompileResult result = Texture::compile(source, "test.ptl");
  EXPECT_TRUE(result.texture) << result.formatted();
  return result.texture;
}

const char* const kTwoFields =
    "in float b;\nvarying vec3 P;\nvarying float a;\n"
    "void main() { gl_FragColor = vec4(b, a, P.x, 1.0); }\n";

TEST(TextureFields, ListsTheFieldsInDeclarationOrder) {
  EXPECT_EQ(compile(kTwoFields)->field_inputs(), (std::vector<std::string>{"b", "a"}));
  EXPECT_TRUE(compile("varying vec3 P;\nvoid main() { gl_FragColor = vec4(P, 1.0); }\n")
                  ->field_inputs()
                  .empty());
  // IR text binds fields too, without the front end.
  const CompileResult ir = Texture::assemble(
      "field %0:f rho\noutput color c %0 %0 %0\n", "t.ir");
  ASSERT_TRUE(ir.texture) << ir.formatted();
  EXPECT_EQ(ir.texture->field_inputs(), std::vector<std::string>{"rho"});
}

TEST(TextureFields, PointsReadTheirFieldValues) {
  const auto texture = compile(kTwoFields);
  const vm::ParameterValues values(texture->executable());
  const std::vector<std::array<float, 3>> points = {{1, 0, 0}, {2, 0, 0}, {3, 0, 0}};
  for (bool reference : {false, true}) {
    PointOptions options;
    options.reference = reference;
    options.fields = {{"b", {0.5f, -1.0f, 7.0f}}, {"not_read", {9.0f, 9.0f, 9.0f}}};
    const auto colors = evaluate_points(*texture, values, points, options);
    ASSERT_EQ(colors.size(), 3u);
    EXPECT_EQ(colors[0][0], 0.5f);
    EXPECT_EQ(colors[1][0], -1.0f);
    EXPECT_EQ(colors[2][0], 7.0f);
    for (const auto& c : colors) EXPECT_EQ(c[1], 0.0f);  // a is not given: 0
    EXPECT_EQ(colors[2][2], 3.0f);
  }
}

TEST(TextureFields, MalformedFieldListsAreUserErrors) {
  const auto texture = compile(kTwoFields);
  const vm::ParameterValues values(texture->executable());
  const std::vector<std::array<float, 3>> points = {{1, 0, 0}, {2, 0, 0}};
  PointOptions options;
  options.fields = {{"b", {1.0f}}};
  try {
    evaluate_points(*texture, values, points, options);
    ADD_FAILURE() << "no error";
  } catch (const UserError& e) {
    EXPECT_STREQ(e.what(), "surface field 'b' needs 2 values (one per point), got 1");
  }
  options.fields = {{"b", {1.0f, 2.0f}}, {"b", {1.0f, 2.0f}}};
  EXPECT_THROW(evaluate_points(*texture, values, points, options), UserError);
}

}  // namespace
}  // namespace proctex::texture
