// proctex's OFF reader: the variants it reads, and every malformed file as an error naming the
// line (the class of files Assimp's reader aborted on or read wrongly).
#include "proctex/mesh/detail/off_reader.h"

#include <gtest/gtest.h>

#include <string>

#include "proctex/base/error.h"

namespace proctex::mesh::detail {
namespace {

std::string error_of(const std::string& text) {
  try {
    read_off(text, "m.off");
  } catch (const UserError& e) {
    return e.what();
  }
  return "";
}

TEST(OffReader, ATriangleAndAQuadAsFans) {
  const MergedMesh m = read_off("OFF\n# comment\n\n5 2 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n9 9 9\n3 0 1 2\n4 1 3 2 0 # a quad\n", "m.off");
  EXPECT_EQ(m.mesh.positions.size(), 4u);  // vertex 4 is used by no face: dropped
  ASSERT_EQ(m.mesh.triangles.size(), 3u);
  // The quad 1 3 2 0 becomes (1 3 2) and (1 2 0), in output indices.
  EXPECT_EQ(m.mesh.triangles[1], (std::array<std::uint32_t, 3>{1, 3, 2}));
  EXPECT_EQ(m.mesh.triangles[2], (std::array<std::uint32_t, 3>{1, 2, 0}));
  EXPECT_FALSE(m.any_color);
  EXPECT_FALSE(m.any_uv);
  for (char has : m.has_normal) EXPECT_EQ(has, 0);
}

TEST(OffReader, CountsOnTheKeywordsLineAndNoKeywordAtAll) {
  EXPECT_EQ(read_off("OFF 3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "m.off").mesh.triangles.size(), 1u);
  EXPECT_EQ(read_off("3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "m.off").mesh.triangles.size(), 1u);
}

TEST(OffReader, ColoursNormalsAndTextureCoordinates) {
  const MergedMesh c = read_off("COFF\n3 1 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 128\n0 1 0 0 0 255 255\n3 0 1 2\n", "m.off");
  ASSERT_TRUE(c.any_color);
  EXPECT_FLOAT_EQ(c.mesh.colors[0][0], 1.0f);
  EXPECT_FLOAT_EQ(c.mesh.colors[1][3], 128.0f / 255.0f);
  const MergedMesh f = read_off("COFF\n3 1 0\n0 0 0 0.5 0.25 1\n1 0 0 0 0 0\n0 1 0 1 1 1\n3 0 1 2\n", "m.off");
  EXPECT_FLOAT_EQ(f.mesh.colors[0][1], 0.25f);
  EXPECT_FLOAT_EQ(f.mesh.colors[0][3], 1.0f);
  const MergedMesh n = read_off("NOFF\n3 1 0\n0 0 0 0 0 2\n1 0 0 0 0 0\n0 1 0 0 0 1\n3 0 1 2\n", "m.off");
  EXPECT_EQ(n.has_normal[0], 1);
  EXPECT_FLOAT_EQ(n.mesh.normals[0][2], 1.0f);  // normalised
  EXPECT_EQ(n.has_normal[1], 0);                // a zero normal is not usable
  const MergedMesh st = read_off("STOFF\n3 1 0\n0 0 0 0 0\n1 0 0 1 0\n0 1 0 0 1\n3 0 1 2\n", "m.off");
  ASSERT_TRUE(st.any_uv);
  EXPECT_FLOAT_EQ(st.mesh.uv[2][1], 1.0f);
}

TEST(OffReader, AFileShorterThanItsHeader) {
  EXPECT_EQ(error_of("OFF\n8 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n# padding so that the size check lets it through\n"),
            "m.off: the file ends after 4 of the 8 vertices its header (line 2) promises");
  EXPECT_EQ(error_of("OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n# padding, padding, padding\n"),
            "m.off: the file ends after 1 of the 2 faces its header (line 2) promises");
  EXPECT_EQ(error_of("OFF\n# nothing else\n"), "m.off: line 2: the file ends before the vertex and face counts");
}

TEST(OffReader, AnIndexPastTheVertices) {
  EXPECT_EQ(error_of("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n"),
            "m.off: line 6: vertex index 7 is out of range (the file has 3 vertices)");
  EXPECT_EQ(error_of("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n"), "m.off: line 6: '-1' is not a vertex index");
  EXPECT_EQ(error_of("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n5 0 1 2\n"),
            "m.off: line 6: the face has 5 vertices, the line lists 3");
}

TEST(OffReader, CountsNoFileCouldHoldAreRejectedBeforeAllocating) {
  EXPECT_EQ(error_of("OFF\n4000000000 1 0\n0 0 0\n"),
            "m.off: line 2: the header promises 4000000000 vertices and 1 faces, more than a file of 25 bytes can hold");
  EXPECT_NE(error_of("OFF\n99999999999999999999999 1 0\n").find("expected the vertex and face counts"), std::string::npos);
}

TEST(OffReader, ValuesThatAreNotNumbersOrNotFinite) {
  EXPECT_EQ(error_of("OFF\n3 1 0\n0 0 0\n1 x 0\n0 1 0\n3 0 1 2\n"), "m.off: line 4: 'x' is not a number");
  EXPECT_EQ(error_of("OFF\n3 1 0\n0 0 0\n1 1e39 0\n0 1 0\n3 0 1 2\n"),
            "m.off: line 4: vertex 1 has a value that is not finite");
  EXPECT_EQ(error_of("OFF\n3 1 0\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n"),
            "m.off: line 4: vertex 1 has a value that is not finite");
  EXPECT_EQ(error_of("OFF\n3 1 0\n0 0 0\n1 0\n0 1 0\n3 0 1 2\n"), "m.off: line 4: vertex 1 has 2 values, 3 expected");
}

TEST(OffReader, VariantsProctexDoesNotRead) {
  EXPECT_EQ(error_of("OFF BINARY\n"), "m.off: line 1: binary OFF is not supported: write it as text");
  EXPECT_EQ(error_of("4OFF\n1 0 0\n0 0 0 0\n"), "m.off: line 1: '4OFF' meshes are not 3D: proctex reads 3D OFF only");
  EXPECT_TRUE(looks_like_off("# a comment\nCNOFF\n"));
  EXPECT_FALSE(looks_like_off("ply\nformat ascii 1.0\n"));
}

}  // namespace
}  // namespace proctex::mesh::detail
