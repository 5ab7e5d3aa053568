// Tests of the mesh module. Every mesh file is written by the test itself, in each format the
// module promises to read, so the expected geometry sits beside the file that encodes it.
#include "proctex/mesh/mesh.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <string>
#include <vector>

#include "proctex/base/error.h"
#include "proctex/base/transform.h"
#include "proctex/mesh/mesh_io.h"
#include "proctex/mesh/normals.h"

namespace proctex::mesh {
namespace {
namespace fs = std::filesystem;

constexpr float kTolerance = 1e-5f;

// A tetrahedron with its right-angled corner at the origin, faces wound counter-clockwise seen
// from outside. Vertex 0 lies on three faces of equal area whose normals are -x, -y and -z.
constexpr const char* kTetrahedronObj = R"(# a tetrahedron
v 0 0 0
v 1 0 0
v 0 1 0
v 0 0 1
f 1 3 2
f 1 2 4
f 1 4 3
f 2 3 4
)";

// The unit cube [0, 1]^3 as quads with one normal per face and uv = the position's two
// coordinates across the face, in axis order ((x, y) on the z faces, (x, z), (y, z)).
constexpr const char* kCubeVertices = R"(v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0
v 0 0 1
v 1 0 1
v 1 1 1
v 0 1 1
vt 0 0
vt 1 0
vt 1 1
vt 0 1
)";
constexpr const char* kCubeNormals = R"(vn 0 0 -1
vn 0 0 1
vn 0 -1 0
vn 0 1 0
vn -1 0 0
vn 1 0 0
)";
constexpr const char* kCubeFacesWithNormals = R"(f 1/1/1 4/4/1 3/3/1 2/2/1
f 5/1/2 6/2/2 7/3/2 8/4/2
f 1/1/3 2/2/3 6/3/3 5/4/3
f 4/1/4 8/4/4 7/3/4 3/2/4
f 1/1/5 5/4/5 8/3/5 4/2/5
f 2/1/6 3/2/6 7/3/6 6/4/6
)";
constexpr const char* kCubeFacesWithoutNormals = R"(f 1/1 4/4 3/3 2/2
f 5/1 6/2 7/3 8/4
f 1/1 2/2 6/3 5/4
f 4/1 8/4 7/3 3/2
f 1/1 5/4 8/3 4/2
f 2/1 3/2 7/3 6/4
)";

class MeshTest : public ::testing::Test {
 protected:
  void SetUp() override {
    static int counter = 0;
    dir_ = fs::temp_directory_path() /
           ("proctex_mesh_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write(const std::string& name, const std::string& bytes) const {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary)
        .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    return p;
  }

  // Loads a file that must fail; checks that Assimp printed nothing and returns the message.
  static std::string load_error(const fs::path& path) {
    ::testing::internal::CaptureStdout();
    ::testing::internal::CaptureStderr();
    std::string message;
    try {
      load_mesh(path);
    } catch (const UserError& e) {
      message = e.what();
    }
    EXPECT_EQ(::testing::internal::GetCapturedStdout(), "");
    EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
    EXPECT_EQ(message.rfind(path.string() + ": ", 0), 0u) << "message: " << message;
    return message;
  }

  fs::path dir_;
};

Vec3f unit(float x, float y, float z) { return normalize(vec3(x, y, z)); }

void expect_near(const Vec3f& actual, const Vec3f& expected, float tolerance = kTolerance) {
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(actual[i], expected[i], tolerance) << "axis " << i;
}

void expect_bounds(const TriangleMesh& mesh, const Vec3f& lo, const Vec3f& hi) {
  const Bounds box = bounds(mesh);
  expect_near(box.lo, lo);
  expect_near(box.hi, hi);
}

// For a closed convex mesh: every normal has unit length and points away from the mean of the
// vertices (a point inside), and every triangle is wound counter-clockwise seen from outside.
void expect_outward(const TriangleMesh& mesh) {
  ASSERT_EQ(mesh.normals.size(), mesh.positions.size());
  Vec3f centre{};
  for (const Vec3f& p : mesh.positions) centre = centre + p * (1.0f / float(mesh.positions.size()));
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    EXPECT_NEAR(length(mesh.normals[v]), 1.0f, kTolerance) << "vertex " << v;
    EXPECT_GT(dot(mesh.normals[v], mesh.positions[v] - centre), 0.0f) << "vertex " << v;
  }
  for (const auto& [a, b, c] : mesh.triangles) {
    const Vec3f& pa = mesh.positions[a];
    const Vec3f face = cross(mesh.positions[b] - pa, mesh.positions[c] - pa);
    EXPECT_GT(dot(face, pa - centre), 0.0f) << "triangle " << a << " " << b << " " << c;
  }
}

// The triangles [first, first + count) with only the vertices they use.
TriangleMesh part(const TriangleMesh& mesh, std::size_t first, std::size_t count) {
  TriangleMesh out;
  std::vector<std::uint32_t> index(mesh.positions.size(), UINT32_MAX);
  for (std::size_t t = first; t < first + count; ++t) {
    std::array<std::uint32_t, 3> triangle{};
    for (std::size_t k = 0; k < 3; ++k) {
      const std::uint32_t v = mesh.triangles[t][k];
      if (index[v] == UINT32_MAX) {
        index[v] = static_cast<std::uint32_t>(out.positions.size());
        out.positions.push_back(mesh.positions[v]);
        out.normals.push_back(mesh.normals[v]);
      }
      triangle[k] = index[v];
    }
    out.triangles.push_back(triangle);
  }
  return out;
}

// Little-endian bytes for the binary formats (the test machines are little-endian).
template <typename T>
void append(std::string& bytes, std::initializer_list<T> values) {
  for (T value : values) {
    char raw[sizeof(T)];
    std::memcpy(raw, &value, sizeof(T));
    bytes.append(raw, sizeof(T));
  }
}

std::string base64(const std::string& bytes) {
  static const char* kDigits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t taken = std::min<std::size_t>(3, bytes.size() - i);
    std::uint32_t group = 0;
    for (std::size_t k = 0; k < 3; ++k)
      group = group << 8 | (k < taken ? static_cast<unsigned char>(bytes[i + k]) : 0u);
    for (std::size_t k = 0; k < 4; ++k)  // n bytes make n + 1 digits; '=' pads to 4
      out += k <= taken ? kDigits[group >> (18 - 6 * k) & 63] : '=';
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// Formats

TEST_F(MeshTest, ObjWithoutNormalsGetsAreaWeightedSmoothNormals) {
  const TriangleMesh mesh = load_mesh(write("tetrahedron.obj", kTetrahedronObj));
  EXPECT_EQ(mesh.positions.size(), 4u);
  EXPECT_EQ(mesh.triangles.size(), 4u);
  EXPECT_TRUE(mesh.uv.empty());
  expect_bounds(mesh, vec3(0, 0, 0), vec3(1, 1, 1));
  expect_outward(mesh);
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    if (mesh.positions[v] == vec3(0, 0, 0)) {
      expect_near(mesh.normals[v], unit(-1, -1, -1));
    }
  }
}

TEST_F(MeshTest, ObjKeepsTheFilesNormalsAndUv) {
  const std::string obj = std::string(kCubeVertices) + kCubeNormals + kCubeFacesWithNormals;
  const TriangleMesh mesh = load_mesh(write("cube.obj", obj));
  EXPECT_EQ(mesh.positions.size(), 24u);  // each corner once per face: the normals differ
  EXPECT_EQ(mesh.triangles.size(), 12u);  // quads, triangulated
  expect_bounds(mesh, vec3(0, 0, 0), vec3(1, 1, 1));
  expect_outward(mesh);
  ASSERT_EQ(mesh.uv.size(), mesh.positions.size());
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    const Vec3f& n = mesh.normals[v];
    const Vec3f& p = mesh.positions[v];
    int axis = 0;
    for (int i = 0; i < 3; ++i)
      if (std::abs(n[i]) > 0.5f) axis = i;
    EXPECT_EQ(std::abs(n[axis]), 1.0f) << "the file's normal, exactly";
    const Vec2f across = axis == 0   ? Vec2f{{p[1], p[2]}}
                         : axis == 1 ? Vec2f{{p[0], p[2]}}
                                     : Vec2f{{p[0], p[1]}};
    EXPECT_EQ(mesh.uv[v], across) << "vertex " << v;
  }
}

TEST_F(MeshTest, ObjSmoothNormalsShowNoCreaseAtUvSeams) {
  const std::string obj = std::string(kCubeVertices) + kCubeFacesWithoutNormals;
  const TriangleMesh mesh = load_mesh(write("cube_uv.obj", obj));
  // A corner's faces give it one to three different uv, so 16 vertices, split at the seams.
  EXPECT_EQ(mesh.positions.size(), 16u);
  EXPECT_EQ(mesh.uv.size(), 16u);
  expect_outward(mesh);
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    for (std::size_t w = 0; w < v; ++w) {
      if (mesh.positions[v] == mesh.positions[w]) {
        EXPECT_EQ(mesh.normals[v], mesh.normals[w]);
      }
    }
    const Vec3f diagonal = normalize(mesh.positions[v] - vec3(0.5f, 0.5f, 0.5f));
    EXPECT_GT(dot(mesh.normals[v], diagonal), 0.9f) << "the three faces at a corner are averaged";
  }
}

TEST_F(MeshTest, AsciiPlyWithUv) {
  const TriangleMesh mesh = load_mesh(write("tetrahedron.ply", R"(ply
format ascii 1.0
comment the tetrahedron of kTetrahedronObj, with uv = (x, y)
element vertex 4
property float x
property float y
property float z
property float s
property float t
element face 4
property list uchar int vertex_indices
end_header
0 0 0 0 0
1 0 0 1 0
0 1 0 0 1
0 0 1 0 0
3 0 2 1
3 0 1 3
3 0 3 2
3 1 2 3
)"));
  EXPECT_EQ(mesh.positions.size(), 4u);
  EXPECT_EQ(mesh.triangles.size(), 4u);
  expect_bounds(mesh, vec3(0, 0, 0), vec3(1, 1, 1));
  expect_outward(mesh);
  ASSERT_EQ(mesh.uv.size(), 4u);
  for (std::size_t v = 0; v < 4; ++v)
    EXPECT_EQ(mesh.uv[v], (Vec2f{{mesh.positions[v][0], mesh.positions[v][1]}}));
}

TEST_F(MeshTest, AsciiPlyWithVertexColours) {
  // Colours as bytes (0..255) become 0..1; a file without alpha gets alpha 1.
  const TriangleMesh mesh = load_mesh(write("coloured.ply", R"(ply
format ascii 1.0
element vertex 3
property float x
property float y
property float z
property uchar red
property uchar green
property uchar blue
element face 1
property list uchar int vertex_indices
end_header
0 0 0 255 0 0
1 0 0 0 255 0
0 1 0 0 0 51
3 0 1 2
)"));
  ASSERT_EQ(mesh.colors.size(), 3u);
  const Vec4f expected[3] = {Vec4f{{1, 0, 0, 1}}, Vec4f{{0, 1, 0, 1}}, Vec4f{{0, 0, 0.2f, 1}}};
  for (std::size_t v = 0; v < 3; ++v) {
    // Vertices may be reordered; find each by its position.
    const int which = mesh.positions[v][0] == 1.0f ? 1 : mesh.positions[v][1] == 1.0f ? 2 : 0;
    for (int c = 0; c < 4; ++c) EXPECT_NEAR(mesh.colors[v][c], expected[which][c], 1e-6f) << v;
  }
}

TEST_F(MeshTest, MeshesWithoutColoursHaveNone) {
  const TriangleMesh mesh = load_mesh(write("plain.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"));
  EXPECT_TRUE(mesh.colors.empty());
}

TEST_F(MeshTest, OffCubeOfQuads) {
  const TriangleMesh mesh = load_mesh(write("cube.off", R"(OFF
# the unit cube, quads wound counter-clockwise seen from outside
8 6 12
0 0 0
1 0 0
1 1 0
0 1 0
0 0 1
1 0 1
1 1 1
0 1 1
4 0 3 2 1
4 4 5 6 7
4 0 1 5 4
4 3 7 6 2
4 0 4 7 3
4 1 2 6 5
)"));
  EXPECT_EQ(mesh.positions.size(), 8u);
  EXPECT_EQ(mesh.triangles.size(), 12u);
  EXPECT_TRUE(mesh.uv.empty());
  expect_bounds(mesh, vec3(0, 0, 0), vec3(1, 1, 1));
  expect_outward(mesh);
}

TEST_F(MeshTest, AsciiStlKeepsFacetNormalsAndReplacesZeroOnes) {
  const TriangleMesh mesh = load_mesh(write("tetrahedron.stl", R"(solid tetrahedron
facet normal 0 0 -1
 outer loop
  vertex 0 0 0
  vertex 0 1 0
  vertex 1 0 0
 endloop
endfacet
facet normal 0 -1 0
 outer loop
  vertex 0 0 0
  vertex 1 0 0
  vertex 0 0 1
 endloop
endfacet
facet normal -1 0 0
 outer loop
  vertex 0 0 0
  vertex 0 0 1
  vertex 0 1 0
 endloop
endfacet
facet normal 0 0 0
 outer loop
  vertex 1 0 0
  vertex 0 1 0
  vertex 0 0 1
 endloop
endfacet
endsolid tetrahedron
)"));
  EXPECT_EQ(mesh.positions.size(), 12u);  // STL has no shared vertices: one normal per facet
  EXPECT_EQ(mesh.triangles.size(), 4u);
  expect_bounds(mesh, vec3(0, 0, 0), vec3(1, 1, 1));
  expect_outward(mesh);
  for (int facet = 0; facet < 3; ++facet) {
    Vec3f expected{};
    expected[2 - facet] = -1;  // the facets' normals in file order: -z, -y, -x
    for (std::uint32_t v : mesh.triangles[static_cast<std::size_t>(facet)])
      EXPECT_EQ(mesh.normals[v], expected);
  }
}

TEST_F(MeshTest, BinaryStl) {
  std::string bytes(80, ' ');  // a header that must not start with "solid"
  append<std::uint32_t>(bytes, {2});
  // Two facets of the square [0, 1]^2 at z = 0, facing +z.
  append<float>(bytes, {0, 0, 1, 0, 0, 0, 1, 0, 0, 1, 1, 0});
  append<std::uint16_t>(bytes, {0});
  append<float>(bytes, {0, 0, 1, 0, 0, 0, 1, 1, 0, 0, 1, 0});
  append<std::uint16_t>(bytes, {0});
  const TriangleMesh mesh = load_mesh(write("square.stl", bytes));
  EXPECT_EQ(mesh.triangles.size(), 2u);
  EXPECT_EQ(mesh.positions.size(), 4u);  // the diagonal's ends are joined: same normal
  expect_bounds(mesh, vec3(0, 0, 0), vec3(1, 1, 0));
  for (const Vec3f& n : mesh.normals) EXPECT_EQ(n, vec3(0, 0, 1));
}

std::string replace(std::string text, const std::string& placeholder, const std::string& value) {
  text.replace(text.find(placeholder), placeholder.size(), value);
  return text;
}

// kTetrahedronObj as glTF buffers: positions, uv, then 16-bit indices.
std::string tetrahedron_buffer() {
  std::string bytes;
  append<float>(bytes, {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1});
  append<float>(bytes, {0, 0, 1, 0, 0, 1, 0.25f, 0.75f});
  append<std::uint16_t>(bytes, {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3});
  return bytes;
}

TEST_F(MeshTest, GltfAppliesTheNodeTreesTransforms) {
  const std::string buffer = tetrahedron_buffer();
  ASSERT_EQ(buffer.size(), 104u);
  // The root moves by +10 in x; its children place the mesh twice: scaled by 2, and mirrored in
  // x and moved up by 5 (a mirror must not turn the triangles inside out).
  const std::string gltf = R"({
  "asset": {"version": "2.0"},
  "scene": 0,
  "scenes": [{"nodes": [0]}],
  "nodes": [
    {"translation": [10, 0, 0], "children": [1, 2]},
    {"scale": [2, 2, 2], "mesh": 0},
    {"translation": [0, 5, 0], "scale": [-1, 1, 1], "mesh": 0}
  ],
  "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "TEXCOORD_0": 1}, "indices": 2}]}],
  "buffers": [{"byteLength": 104, "uri": "data:application/octet-stream;base64,@BUFFER@"}],
  "bufferViews": [
    {"buffer": 0, "byteOffset": 0, "byteLength": 48},
    {"buffer": 0, "byteOffset": 48, "byteLength": 32},
    {"buffer": 0, "byteOffset": 80, "byteLength": 24}
  ],
  "accessors": [
    {"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3",
     "min": [0, 0, 0], "max": [1, 1, 1]},
    {"bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC2"},
    {"bufferView": 2, "componentType": 5123, "count": 12, "type": "SCALAR"}
  ]
})";
  const TriangleMesh mesh =
      load_mesh(write("two_tetrahedra.gltf", replace(gltf, "@BUFFER@", base64(buffer))));
  ASSERT_EQ(mesh.positions.size(), 8u);
  ASSERT_EQ(mesh.triangles.size(), 8u);
  const TriangleMesh scaled = part(mesh, 0, 4), mirrored = part(mesh, 4, 4);
  expect_bounds(scaled, vec3(10, 0, 0), vec3(12, 2, 2));
  expect_bounds(mirrored, vec3(9, 5, 0), vec3(10, 6, 1));
  expect_outward(scaled);
  expect_outward(mirrored);
  ASSERT_EQ(mesh.uv.size(), 8u);
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    // glTF's v runs down the image; Assimp turns (0.25, 0.75) into (0.25, 1 - 0.75).
    if (mesh.positions[v] == vec3(10, 0, 2)) {
      EXPECT_EQ(mesh.uv[v], (Vec2f{{0.25f, 0.25f}}));
    }
  }
}

TEST_F(MeshTest, GlbTransformsTheFilesNormalsByTheInverseTranspose) {
  // The triangle x + y + z = 1 with its normal at every corner, stretched by 2 in x.
  std::string bin;
  const float n = 1.0f / std::sqrt(3.0f);
  append<float>(bin, {1, 0, 0, 0, 1, 0, 0, 0, 1});
  append<float>(bin, {n, n, n, n, n, n, n, n, n});
  std::string json = R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
  "nodes": [{"scale": [2, 1, 1], "mesh": 0}],
  "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1}}]}],
  "buffers": [{"byteLength": 72}],
  "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36},
                  {"buffer": 0, "byteOffset": 36, "byteLength": 36}],
  "accessors": [
    {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
     "min": [0, 0, 0], "max": [1, 1, 1]},
    {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC3"}
  ]})";
  json.append((4 - json.size() % 4) % 4, ' ');  // chunks are 4-byte aligned
  std::string glb;
  append<std::uint32_t>(
      glb, {0x46546C67u, 2, static_cast<std::uint32_t>(12 + 8 + json.size() + 8 + bin.size())});
  append<std::uint32_t>(glb, {static_cast<std::uint32_t>(json.size()), 0x4E4F534Au});  // "JSON"
  glb += json;
  append<std::uint32_t>(glb, {static_cast<std::uint32_t>(bin.size()), 0x004E4942u});  // "BIN\0"
  glb += bin;
  const TriangleMesh mesh = load_mesh(write("triangle.glb", glb));
  ASSERT_EQ(mesh.positions.size(), 3u);
  ASSERT_EQ(mesh.triangles.size(), 1u);
  expect_bounds(mesh, vec3(0, 0, 0), vec3(2, 1, 1));
  // The stretched plane x/2 + y + z = 1 has normal (1, 2, 2) / 3.
  for (const Vec3f& normal : mesh.normals) expect_near(normal, unit(1, 2, 2));
}

// ---------------------------------------------------------------------------------------------
// normals.h

TEST(SmoothNormals, OfAnOctahedronPointAlongTheAxes) {
  TriangleMesh octahedron;
  octahedron.positions = {vec3(1, 0, 0),  vec3(-1, 0, 0), vec3(0, 1, 0),
                          vec3(0, -1, 0), vec3(0, 0, 1),  vec3(0, 0, -1)};
  for (std::uint32_t x : {0u, 1u})
    for (std::uint32_t y : {2u, 3u})
      for (std::uint32_t z : {4u, 5u}) {
        // (x, y, z) is counter-clockwise seen from outside when the octant's signs multiply to +1.
        const int sign = (x == 0 ? 1 : -1) * (y == 2 ? 1 : -1) * (z == 4 ? 1 : -1);
        octahedron.triangles.push_back(sign > 0 ? std::array{x, y, z} : std::array{x, z, y});
      }
  const std::vector<Vec3f> normals = smooth_normals(octahedron);
  ASSERT_EQ(normals.size(), 6u);
  for (std::size_t v = 0; v < 6; ++v) expect_near(normals[v], octahedron.positions[v]);
}

TEST(SmoothNormals, WeightFacesByAreaAndJoinVerticesAtOnePosition) {
  TriangleMesh mesh;
  mesh.positions = {
      vec3(0, 0, 0), vec3(2, 0, 0), vec3(0, 2, 0),  // area 2, facing +z
      vec3(0, 0, 0), vec3(0, 0, 1), vec3(1, 0, 0),  // area 1/2, facing +y, origin split off
      vec3(5, 5, 5),                                // on no triangle
      vec3(7, 0, 0), vec3(8, 0, 0), vec3(9, 0, 0),  // a degenerate triangle
  };
  mesh.triangles = {{0, 1, 2}, {3, 4, 5}, {7, 8, 9}};
  const std::vector<Vec3f> normals = smooth_normals(mesh);
  ASSERT_EQ(normals.size(), mesh.positions.size());
  expect_near(normals[0], unit(0, 1, 4));  // 4 (0, 0, 1) + 1 (0, 1, 0)
  EXPECT_EQ(normals[3], normals[0]);
  expect_near(normals[1], vec3(0, 0, 1));
  expect_near(normals[4], vec3(0, 1, 0));
  for (std::size_t v : {6u, 7u, 8u, 9u}) EXPECT_EQ(normals[v], vec3(0, 1, 0)) << "vertex " << v;
}

TEST(Bounds, OfAMeshAndOfNone) {
  TriangleMesh mesh;
  mesh.positions = {vec3(1, 2, 3), vec3(5, 4, 3), vec3(3, -3, 4)};
  const Bounds box = bounds(mesh);
  EXPECT_EQ(box.lo, vec3(1, -3, 3));
  EXPECT_EQ(box.hi, vec3(5, 4, 4));
  const Bounds none = bounds(TriangleMesh{});
  EXPECT_EQ(none.lo, vec3(0, 0, 0));
  EXPECT_EQ(none.hi, vec3(0, 0, 0));
}

TEST(NormalizedToUnit, CentresTheBoxAndScalesItsLargestExtentToTheSize) {
  TriangleMesh mesh;
  mesh.positions = {vec3(1, 2, 3), vec3(5, 4, 3), vec3(3, 3, 4)};
  mesh.normals = {vec3(0, 0, 1), vec3(0, 1, 0), vec3(1, 0, 0)};
  mesh.uv = {Vec2f{{0, 0}}, Vec2f{{1, 0}}, Vec2f{{0, 1}}};
  mesh.triangles = {{0, 1, 2}};
  const TriangleMesh framed = normalized_to_unit(mesh, 2.0f);  // extent 4: scale by 1/2
  ASSERT_EQ(framed.positions.size(), 3u);
  expect_near(framed.positions[0], vec3(-1, -0.5f, -0.25f));
  expect_near(framed.positions[1], vec3(1, 0.5f, -0.25f));
  expect_near(framed.positions[2], vec3(0, 0, 0.25f));
  EXPECT_EQ(framed.normals, mesh.normals);
  EXPECT_EQ(framed.uv, mesh.uv);
  EXPECT_EQ(framed.triangles, mesh.triangles);

  TriangleMesh point;
  point.positions = {vec3(3, 3, 3), vec3(3, 3, 3)};
  const TriangleMesh moved = normalized_to_unit(point, 1.0f);
  for (const Vec3f& p : moved.positions) EXPECT_EQ(p, vec3(0, 0, 0));
}

// ---------------------------------------------------------------------------------------------
// Broken input: a UserError starting with the path, and nothing printed

// Bytes with the high bit set, so that no text format finds a keyword in them.
std::string garbage() {
  std::string bytes;
  for (unsigned i = 0; i < 300; ++i) bytes += static_cast<char>(0x80u | ((i * 167u + 13u) & 0x7Fu));
  return bytes;
}

TEST_F(MeshTest, AMissingFile) {
  EXPECT_EQ(load_error(dir_ / "nowhere.obj"), (dir_ / "nowhere.obj").string() + ": no such file");
}

TEST_F(MeshTest, ADirectory) {
  fs::create_directories(dir_ / "folder.obj");
  EXPECT_NE(load_error(dir_ / "folder.obj").find("not a regular file"), std::string::npos);
}

TEST_F(MeshTest, AnEmptyFile) {
  for (const char* name : {"empty.obj", "empty.ply", "empty.stl", "empty.gltf"}) {
    const fs::path path = write(name, "");
    EXPECT_EQ(load_error(path), path.string() + ": the file is empty");
  }
}

TEST_F(MeshTest, GarbageBytes) {
  // The OBJ reader skips what it does not understand, so garbage reads as a file without faces.
  EXPECT_NE(load_error(write("garbage.obj", garbage())).find("has no triangles"),
            std::string::npos);
  const std::string ply = load_error(write("garbage.ply", garbage()));
  EXPECT_NE(ply.find("cannot read the mesh: "), std::string::npos);
  EXPECT_NE(ply.find("magic number"), std::string::npos) << "Assimp's own reason: " << ply;
  const std::string stl = load_error(write("garbage.stl", garbage()));
  EXPECT_NE(stl.find("cannot read the mesh: "), std::string::npos);
  EXPECT_NE(stl.find("STL"), std::string::npos) << "Assimp's own reason: " << stl;
  EXPECT_NE(load_error(write("garbage.glb", garbage())).find("cannot read the mesh: "),
            std::string::npos);
}

TEST_F(MeshTest, AnIndexOutOfRange) {
  const std::string obj =
      load_error(write("bad_index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n"));
  EXPECT_NE(obj.find("out of range"), std::string::npos) << obj;  // Assimp's OBJ reader says so
  const std::string ply = load_error(write("bad_index.ply", R"(ply
format ascii 1.0
element vertex 3
property float x
property float y
property float z
element face 1
property list uchar int vertex_indices
end_header
0 0 0
1 0 0
0 1 0
3 0 1 9
)"));
  // Assimp's PLY reader passes the index through; load_mesh catches it.
  EXPECT_NE(ply.find("vertex index 9 is out of range (the mesh has 3 vertices)"), std::string::npos)
      << ply;
}

TEST_F(MeshTest, ANonFiniteVertex) {
  EXPECT_NE(load_error(write("nan.obj", "v 0 0 0\nv 1 0 nan\nv 0 1 0\nf 1 2 3\n"))
                .find("a vertex is not finite: (1, 0, nan)"),
            std::string::npos);
  EXPECT_NE(load_error(write("inf.obj", "v 0 0 0\nv 1 0 1e39\nv 0 1 0\nf 1 2 3\n"))
                .find("a vertex is not finite: (1, 0, inf)"),
            std::string::npos);
}

// Found by a sweep of hostile files: a truncated OFF aborted the process inside Assimp, and an
// index past the vertex count was clamped and rendered. Both are proctex's OFF reader's errors
// now, and a file Assimp does fail on (the same truncated OFF without its extension would be
// read by Assimp's OFF reader, had proctex not recognised it) only ends its child process.
TEST_F(MeshTest, HostileOffFilesAreErrorsWithTheLine) {
  const std::string cut = "OFF\n8 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n# more bytes than six per vertex\n";
  for (const char* name : {"cut.off", "cut.OFF", "cut_without_extension"}) {
    const fs::path path = write(name, cut);
    EXPECT_EQ(load_error(path), path.string() + ": the file ends after 4 of the 8 vertices its header (line 2) promises");
  }
  const fs::path bad = write("bad_index.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n");
  EXPECT_EQ(load_error(bad), bad.string() + ": line 6: vertex index 7 is out of range (the file has 3 vertices)");
}

// Truncated and corrupted files of every format Assimp reads give a UserError naming the file
// (whatever Assimp makes of them), never a crash of this process.
TEST_F(MeshTest, CutAndCorruptedFilesOfEveryFormatAreErrors) {
  const std::string ply = "ply\nformat binary_little_endian 1.0\nelement vertex 1000\nproperty float x\n"
                          "property float y\nproperty float z\nelement face 1000\nproperty list uchar int vertex_indices\n"
                          "end_header\n" + std::string(40, '\x01');
  std::string stl(84, '\0');
  stl[80] = '\x10';  // a binary STL header promising 16 triangles, and none of them
  const std::pair<const char*, std::string> files[] = {
      {"cut.ply", ply},
      {"cut.stl", stl},
      {"cut.obj", "v 0 0 0\nv 1 0 0\nf 1 2 3 4 5\n"},
      {"cut.gltf", "{\"asset\": {\"version\": \"2.0\"}, \"meshes\": [{\"primitives\": [{\"attributes\": {\"POSITION\": 7}}]}]}"},
      {"cut.glb", std::string("glTF\x02\0\0\0\xff\xff\0\0", 12)},
  };
  for (const auto& [name, bytes] : files) {
    const fs::path path = write(name, bytes);
    const std::string message = load_error(path);
    EXPECT_EQ(message.rfind(path.string() + ": ", 0), 0u) << name << ": " << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

// The reader process standing in for Assimp failing: whatever it does, load_mesh reports it.
TEST_F(MeshTest, AReaderThatAbortsCrashesOrAnswersNonsenseIsAnError) {
  const fs::path file = write("fine.obj", kTetrahedronObj);
  struct Case {
    const char* script;
    const char* message;
  };
  const Case cases[] = {
      {"echo 'ai_assert failure in TriangulateProcess.cpp(238): numOut != pMesh->mNumFaces' >&2; kill -ABRT $$",
       "cannot read the mesh: Assimp failed on it: it aborted (an internal assertion failed): ai_assert failure in "
       "TriangulateProcess.cpp(238): numOut != pMesh->mNumFaces"},
      {"kill -SEGV $$", "cannot read the mesh: Assimp failed on it: it crashed (SIGSEGV)"},
      {"printf 'PTXM garbage'", "cannot read the mesh: the mesh reader's answer was cut short or malformed"},
  };
  for (const Case& c : cases) {
    const fs::path helper = write("helper.sh", std::string("#!/bin/sh\n") + c.script + "\n");
    fs::permissions(helper, fs::perms::owner_all);
    setenv("PROCTEX_MESH_IMPORT", helper.c_str(), 1);
    const std::string message = load_error(file);
    unsetenv("PROCTEX_MESH_IMPORT");
    EXPECT_EQ(message, file.string() + ": " + c.message);
  }
  EXPECT_EQ(load_mesh(file).triangles.size(), 4u);  // the real reader again
}

// Assimp's PLY reader spun for minutes on a malformed header (the mesh fuzzer's finding): the
// header is checked line by line first.
TEST_F(MeshTest, MalformedPlyHeadersAreErrorsWithTheLine) {
  const std::string good = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                           "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
                           "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  EXPECT_EQ(load_mesh(write("good.ply", good)).triangles.size(), 1u);
  auto error_for = [&](const std::string& from, const std::string& to) {
    std::string text = good;
    text.replace(text.find(from), from.size(), to);
    return load_error(write("bad.ply", text));
  };
  const std::string bad = (dir_ / "bad.ply").string();
  EXPECT_EQ(error_for("format ascii 1.0", "format binary_little_endian 1.0,"),
            bad + ": line 2: expected 'format ascii|binary_little_endian|binary_big_endian 1.0', found "
                  "'format binary_little_endian 1.0,'");
  EXPECT_EQ(error_for("element vertex 3", "eleMent vertex 3"), bad + ": line 3: unexpected header line 'eleMent vertex 3'");
  EXPECT_EQ(error_for("property float y", "property flaot y"),
            bad + ": line 5: expected 'property TYPE NAME' or 'property list COUNT_TYPE TYPE NAME' with PLY's types, "
                  "found 'property flaot y'");
  EXPECT_EQ(error_for("element vertex 3", "element vertex 3000000000"),
            bad + ": the PLY header's elements need at least 18000000002 bytes, the file has 26 after its header");
  EXPECT_EQ(error_for("end_header\n", ""), bad + ": line 9: unexpected header line '0 0 0'");
  EXPECT_EQ(load_error(write("bad.ply", "ply\nformat ascii 1.0\n")), bad + ": the PLY header has no end_header line");
}

TEST_F(MeshTest, FromMemoryLikeFromAFile) {
  const TriangleMesh mesh = load_mesh_from_memory(kTetrahedronObj, "tetra.obj");
  EXPECT_EQ(mesh.triangles.size(), 4u);
  EXPECT_EQ(load_mesh_from_memory("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "t.off").triangles.size(), 1u);
  try {
    load_mesh_from_memory("", "empty.ply");
    ADD_FAILURE() << "no error";
  } catch (const UserError& e) {
    EXPECT_STREQ(e.what(), "empty.ply: the file is empty");
  }
}

TEST_F(MeshTest, NoTriangles) {
  EXPECT_NE(load_error(write("lines.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2 3\n"))
                .find("the file has no triangles"),
            std::string::npos);
}

}  // namespace
}  // namespace proctex::mesh
