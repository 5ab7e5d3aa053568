#include "proctex/mesh/mesh_io.h"

#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <variant>
#include <vector>

#include "proctex/base/child_process.h"
#include "proctex/base/error.h"
#include "proctex/base/transform.h"
#include "proctex/mesh/detail/merged_mesh.h"
#include "proctex/mesh/detail/mesh_message.h"
#include "proctex/mesh/detail/off_reader.h"
#include "proctex/mesh/normals.h"

// Assimp logs through its DefaultLogger, which is a NullLogger until someone creates one. proctex
// never does, so importers print nothing; their warnings (OFF's clamped indices among them) are
// lost, which is why load_mesh checks what it is given instead of trusting the logs.

namespace proctex::mesh {
namespace fs = std::filesystem;
namespace {

using detail::MergedMesh;

// CPU seconds the importer may take: far more than any real mesh needs (a 100 MB PLY takes a few).
constexpr int kImportCpuSeconds = 120;

constexpr std::uint32_t kUnmapped = std::numeric_limits<std::uint32_t>::max();

// Assimp's messages sometimes span lines; the CLI prints a UserError as one line.
std::string one_line(std::string text) {
  for (char& c : text)
    if (c == '\n' || c == '\r') c = ' ';
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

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

// Assimp's own messages for a missing or empty file differ per format; these say it plainly.
void check_readable(const fs::path& path) {
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (!fs::exists(status)) throw mesh_error(path, "no such file");
  if (!fs::is_regular_file(status)) throw mesh_error(path, "not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw mesh_error(path, std::string("cannot open: ") + std::strerror(errno));
  if (in.peek() == std::ifstream::traits_type::eof()) throw mesh_error(path, "the file is empty");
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

// The child process's work: Assimp reads and merges the file, and the result (or the error)
// goes back through fd. Nothing here uses threads.
void import_in_child(int fd, const fs::path& path, std::string_view memory) {
  try {
    Assimp::Importer importer;
    const aiScene& scene = import_scene(importer, path, memory);
    detail::send_mesh(fd, merge_scene(scene, path));
  } catch (const UserError& e) {
    detail::send_error(fd, e.what());
  } catch (const std::exception& e) {
    detail::send_error(fd, path.string() + ": cannot read the mesh: " + one_line(e.what()));
  }
}

// Assimp runs in a child process: on hostile files it can abort (ai_assert), crash or loop,
// which would take proctex down with it. What the child sends back is checked again here.
MergedMesh import_isolated(const fs::path& path, std::string_view memory) {
  ChildOutcome outcome;
  try {
    outcome = run_in_child_process([&](int fd) { import_in_child(fd, path, memory); }, kImportCpuSeconds);
  } catch (const std::runtime_error& e) {
    throw mesh_error(path, std::string("cannot start the mesh reader: ") + e.what());
  }
  auto message = detail::receive(outcome.output);
  if (!message || !outcome.exited || outcome.exit_status != 0)
    throw mesh_error(path, "cannot read the mesh: Assimp failed on it: " + describe_failure(outcome));
  if (auto* error = std::get_if<std::string>(&*message)) throw UserError(*error);
  return std::move(std::get<MergedMesh>(*message));
}

// An OFF file by its extension, or by its first keyword (Assimp would recognise it by content
// and read it with its own OFF reader).
bool is_off(const fs::path& path, std::string_view start) {
  std::string ext = path.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".off" || detail::looks_like_off(start);
}

std::string read_start(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::string start(4096, '\0');
  in.read(start.data(), static_cast<std::streamsize>(start.size()));
  start.resize(static_cast<std::size_t>(in.gcount()));
  return start;
}

std::string read_whole_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw mesh_error(path, std::string("cannot read: ") + std::strerror(errno));
  return text;
}

// Smooth normals where the file gave none, and no uv or colours when no part had them.
TriangleMesh finish(MergedMesh merged, const fs::path& path) {
  TriangleMesh& mesh = merged.mesh;
  if (mesh.triangles.empty()) throw mesh_error(path, "the file has no triangles");
  if (!merged.any_uv) mesh.uv.clear();
  if (!merged.any_color) mesh.colors.clear();

  bool all_normals_from_file = true;
  for (char has : merged.has_normal) all_normals_from_file = all_normals_from_file && has;
  if (!all_normals_from_file) {
    const std::vector<Vec3f> smooth = smooth_normals(mesh);
    for (std::size_t v = 0; v < mesh.normals.size(); ++v)
      if (!merged.has_normal[v]) mesh.normals[v] = smooth[v];
  }
  return std::move(merged.mesh);
}

}  // namespace

TriangleMesh load_mesh(const fs::path& path) {
  check_readable(path);
  if (is_off(path, read_start(path))) return finish(detail::read_off(read_whole_file(path), path.string()), path);
  return finish(import_isolated(path, std::string_view()), path);
}

TriangleMesh load_mesh_from_memory(std::string_view bytes, const fs::path& name) {
  if (bytes.empty()) throw mesh_error(name, "the file is empty");
  if (is_off(name, bytes.substr(0, 4096))) return finish(detail::read_off(bytes, name.string()), name);
  return finish(import_isolated(name, bytes), name);  // bytes.data() is not null: read from memory
}

}  // namespace proctex::mesh
