#include "proctex/mesh/mesh_io.h"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <variant>
#include <vector>

#include "proctex/base/child_process.h"
#include "proctex/base/companion_files.h"
#include "proctex/base/error.h"
#include "proctex/mesh/detail/merged_mesh.h"
#include "proctex/mesh/detail/mesh_message.h"
#include "proctex/mesh/detail/off_reader.h"
#include "proctex/mesh/detail/ply_header_check.h"
#include "proctex/mesh/normals.h"

#ifndef PROCTEX_MESH_IMPORT_HELPER
#error "PROCTEX_MESH_IMPORT_HELPER must name the built proctex-mesh-import"
#endif

namespace proctex::mesh {
namespace fs = std::filesystem;
namespace {

using detail::MergedMesh;


// CPU seconds the importer may take: 5 and 1 more per MiB, several times what real meshes need
// (a 100 MiB PLY takes a few seconds); a hostile file Assimp spins on fails that soon.
int import_cpu_seconds(std::uint64_t bytes) { return 5 + static_cast<int>(std::min<std::uint64_t>(bytes >> 20, 3600)); }

UserError mesh_error(const fs::path& path, const std::string& what) {
  return UserError(path.string() + ": " + what);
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

// Assimp runs in a process of its own (proctex-mesh-import): on hostile files it can abort
// (ai_assert), crash or loop, which would take proctex down with it. What comes back is checked
// again here (detail::receive).
MergedMesh import_isolated(const fs::path& path, std::string_view memory, std::uint64_t bytes) {
  const std::string helper = import_helper_path().string();
  const std::vector<std::string> argv = memory.data() == nullptr
                                            ? std::vector<std::string>{helper, path.string()}
                                            : std::vector<std::string>{helper, "--stdin", path.string()};
  ChildOutcome outcome;
  try {
    // 8 GiB and 64 bytes per byte of file: a header claiming absurd counts fails, not the machine.
    const std::uint64_t address_space = (std::uint64_t{8} << 30) + 64 * bytes;
    outcome = run_program(argv, memory, import_cpu_seconds(bytes), address_space);
  } catch (const std::runtime_error& e) {
    throw mesh_error(path, std::string("cannot start the mesh reader: ") + e.what());
  }
  auto message = detail::receive(outcome.output);
  if (!outcome.exited || outcome.exit_status != 0)
    throw mesh_error(path, "cannot read the mesh: Assimp failed on it: " + describe_failure(outcome));
  if (!message) throw mesh_error(path, "cannot read the mesh: the mesh reader's answer was cut short or malformed");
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

std::string read_start(const fs::path& path, std::size_t size) {
  std::ifstream in(path, std::ios::binary);
  std::string start(size, '\0');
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

fs::path import_helper_path() {
  constexpr const char* kImportHelper = "proctex-mesh-import";
  if (const char* given = std::getenv("PROCTEX_MESH_IMPORT"); given && *given) return given;
  if (auto found = find_companion(kImportHelper, PROCTEX_MESH_IMPORT_HELPER)) return *found;
  throw UserError(missing_companion_message("cannot import meshes", kImportHelper, PROCTEX_MESH_IMPORT_HELPER));
}

TriangleMesh load_mesh(const fs::path& path) {
  check_readable(path);
  const std::string start = read_start(path, detail::kPlyHeaderLimit);
  if (is_off(path, start)) return finish(detail::read_off(read_whole_file(path), path.string()), path);
  std::error_code ec;
  const std::uint64_t size = fs::file_size(path, ec);
  if (detail::looks_like_ply(start)) detail::check_ply_header(start, size, path.string());
  return finish(import_isolated(path, std::string_view(), size), path);
}

TriangleMesh load_mesh_from_memory(std::string_view bytes, const fs::path& name) {
  if (bytes.empty()) throw mesh_error(name, "the file is empty");
  if (is_off(name, bytes.substr(0, 4096))) return finish(detail::read_off(bytes, name.string()), name);
  if (detail::looks_like_ply(bytes)) detail::check_ply_header(bytes.substr(0, detail::kPlyHeaderLimit), bytes.size(), name.string());
  return finish(import_isolated(name, bytes, bytes.size()), name);  // bytes.data() is not null: read from memory
}

}  // namespace proctex::mesh
