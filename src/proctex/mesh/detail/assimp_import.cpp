#include "proctex/mesh/detail/assimp_import.h"

#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "proctex/base/error.h"
#include "proctex/base/transform.h"

// Assimp logs through its DefaultLogger, which is a NullLogger until someone creates one. proctex
// never does, so importers print nothing; their warnings (OFF's clamped indices among them) are
// lost, which is why the import checks what it is given instead of trusting the logs.

namespace proctex::mesh::detail {
namespace fs = std::filesystem;
namespace {

constexpr std::uint32_t kUnmapped = std::numeric_limits<std::uint32_t>::max();

UserError mesh_error(const fs::path& path, const std::string& what) {
  return UserError(path.string() + ": " + what);
}

std::string format_vector(const aiVector3D& v, int components) {
  std::ostringstream out;
  out << '(' << v.x << ", " << v.y;
  if (components == 3) out << ", " << v.z;
  out << ')';
  return out.str();
}

bool is_finite(const aiVector3D& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// Checks the scene as the importer built it, before post-processing: joining identical vertices
// merges a NaN position into its neighbour (NaN compares equal to nothing, so the spatial sort
// misplaces it), and the PLY importer passes indices past the vertex array through unchecked.
void check_imported_meshes(const aiScene& scene, const fs::path& path) {
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
    const aiMesh& mesh = *scene.mMeshes[m];
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      if (!is_finite(mesh.mVertices[v]))
        throw mesh_error(path, "a vertex is not finite: " + format_vector(mesh.mVertices[v], 3));
      if (mesh.HasTextureCoords(0) && !is_finite(mesh.mTextureCoords[0][v]))
        throw mesh_error(path, "a texture coordinate is not finite: " +
                                   format_vector(mesh.mTextureCoords[0][v], 2));
      if (mesh.HasVertexColors(0)) {
        const aiColor4D& c = mesh.mColors[0][v];
        if (!std::isfinite(c.r) || !std::isfinite(c.g) || !std::isfinite(c.b) || !std::isfinite(c.a))
          throw mesh_error(path, "a vertex colour is not finite: " +
                                     format_vector(aiVector3D(c.r, c.g, c.b), 3));
      }
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      for (unsigned k = 0; k < face.mNumIndices; ++k) {
        if (face.mIndices[k] >= mesh.mNumVertices)
          throw mesh_error(path, "vertex index " + std::to_string(face.mIndices[k]) +
                                     " is out of range (the mesh has " +
                                     std::to_string(mesh.mNumVertices) + " vertices)");
      }
    }
  }
}

// Reads the file (or, given `memory`, those bytes with the format named by the path's
// extension) and triangulates it; the scene belongs to `importer`.
const aiScene& import_scene(Assimp::Importer& importer, const fs::path& path, std::string_view memory) {
  // A file with bones but no meshes (BVH, MD5) would otherwise become a made-up skeleton mesh.
  importer.SetPropertyBool(AI_CONFIG_IMPORT_NO_SKELETON_MESHES, true);
  auto fail = [&] {
    return mesh_error(path, "cannot read the mesh: " + one_line(importer.GetErrorString()));
  };
  try {
    // No post-processing yet (flags 0), so that check_imported_meshes sees the importer's data.
    const std::string hint = path.extension().string().empty() ? "" : path.extension().string().substr(1);
    // An empty view without data means the file itself.
    const aiScene* scene = memory.data() == nullptr
                               ? importer.ReadFile(path.string(), 0)
                               : importer.ReadFileFromMemory(memory.data(), memory.size(), 0, hint.c_str());
    if (scene == nullptr) throw fail();
    if (scene->mNumMeshes == 0 || scene->mRootNode == nullptr)
      throw mesh_error(path, "the file has no triangles");
    check_imported_meshes(*scene, path);
    scene = importer.ApplyPostProcessing(aiProcess_Triangulate | aiProcess_JoinIdenticalVertices);
    if (scene == nullptr) throw fail();
    return *scene;
  } catch (const UserError&) {
    throw;
  } catch (const std::exception& e) {  // Assimp catches its own errors; this is a last guard
    throw mesh_error(path, "cannot read the mesh: " + one_line(e.what()));
  }
}

// Appends the triangles of `source` placed by `object_to_world`, with only the vertices they use.
void append_instance(MergedMesh& merged, const aiMesh& source, const aiMatrix4x4& object_to_world,
                     const fs::path& path) {
  TriangleMesh& out = merged.mesh;
  const aiMatrix3x3 linear(object_to_world);
  // Normals transform by the inverse transpose; a singular transform gives NaN normals, which
  // are then replaced by smooth ones like any other unusable normal.
  const aiMatrix3x3 normal_matrix = aiMatrix3x3(linear).Inverse().Transpose();
  const bool mirrored = linear.Determinant() < 0;
  const bool has_uv = source.HasTextureCoords(0);
  const bool has_color = source.HasVertexColors(0);

  std::vector<std::uint32_t> output_index(source.mNumVertices, kUnmapped);
  auto output_vertex = [&](unsigned v) {
    if (output_index[v] != kUnmapped) return output_index[v];
    if (out.positions.size() >= kUnmapped)
      throw mesh_error(path, "too many vertices (at most " + std::to_string(kUnmapped) + ")");
    const aiVector3D p = object_to_world * source.mVertices[v];
    if (!is_finite(p))
      throw mesh_error(path, "a node transform takes a vertex to a non-finite position: " +
                                 format_vector(source.mVertices[v], 3) + " goes to " +
                                 format_vector(p, 3));
    out.positions.push_back(vec3(p.x, p.y, p.z));
    Vec3f normal{};
    bool usable = false;
    if (source.HasNormals()) {
      aiVector3D n = normal_matrix * source.mNormals[v];
      const float len = n.Length();
      usable = std::isfinite(len) && len > 0.0f;
      if (usable) n /= len;
      normal = vec3(n.x, n.y, n.z);
    }
    out.normals.push_back(usable ? normal : Vec3f{});
    merged.has_normal.push_back(usable ? 1 : 0);
    merged.any_uv = merged.any_uv || has_uv;
    const aiVector3D uv = has_uv ? source.mTextureCoords[0][v] : aiVector3D(0, 0, 0);
    out.uv.push_back(Vec2f{{uv.x, uv.y}});
    // A part without colours, merged with parts that have them, is white: it shows its texture.
    merged.any_color = merged.any_color || has_color;
    const aiColor4D color = has_color ? source.mColors[0][v] : aiColor4D(1, 1, 1, 1);
    out.colors.push_back(Vec4f{{color.r, color.g, color.b, color.a}});
    output_index[v] = static_cast<std::uint32_t>(out.positions.size() - 1);
    return output_index[v];
  };

  for (unsigned f = 0; f < source.mNumFaces; ++f) {
    const aiFace& face = source.mFaces[f];
    if (face.mNumIndices != 3) continue;  // a point or a line
    std::array<std::uint32_t, 3> triangle{};
    for (unsigned k = 0; k < 3; ++k) {
      if (face.mIndices[k] >= source.mNumVertices)  // post-processing should keep them valid
        throw mesh_error(path, "vertex index " + std::to_string(face.mIndices[k]) +
                                   " is out of range after triangulation");
      triangle[k] = output_vertex(face.mIndices[k]);
    }
    if (mirrored) std::swap(triangle[1], triangle[2]);
    out.triangles.push_back(triangle);
  }
}

// Walks the node tree (with an explicit stack: a file can nest nodes deeper than the call stack
// allows) and merges every mesh each node refers to.
MergedMesh merge_scene(const aiScene& scene, const fs::path& path) {
  MergedMesh merged;
  std::vector<std::pair<const aiNode*, aiMatrix4x4>> pending{
      {scene.mRootNode, scene.mRootNode->mTransformation}};
  while (!pending.empty()) {
    const auto [node, node_to_world] = pending.back();
    pending.pop_back();
    for (unsigned k = 0; k < node->mNumMeshes; ++k) {
      const unsigned m = node->mMeshes[k];
      if (m >= scene.mNumMeshes)
        throw mesh_error(path, "a node refers to mesh " + std::to_string(m) +
                                   ", but the file has " + std::to_string(scene.mNumMeshes));
      append_instance(merged, *scene.mMeshes[m], node_to_world, path);
    }
    // Children in reverse, so that they are merged in file order.
    for (unsigned c = node->mNumChildren; c-- > 0;) {
      const aiNode* child = node->mChildren[c];
      pending.emplace_back(child, node_to_world * child->mTransformation);
    }
  }
  return merged;
}

}  // namespace

std::string one_line(std::string text) {
  for (char& c : text)
    if (c == '\n' || c == '\r') c = ' ';
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

MergedMesh import_with_assimp(const fs::path& path, std::string_view memory) {
  Assimp::Importer importer;
  return merge_scene(import_scene(importer, path, memory), path);
}

}  // namespace proctex::mesh::detail
