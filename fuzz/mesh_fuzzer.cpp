// libFuzzer target for the mesh loader: the first byte picks the format (OBJ, PLY, OFF, STL,
// glTF, GLB), the rest is the file, read through memory (mesh::load_mesh_from_memory). Any bytes
// must give a mesh whose indices are in range and values finite, or a UserError naming the file.
// Assimp runs in a child process, so its own crashes end only the child; what this finds is in
// proctex. Run with scripts/fuzz mesh.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "proctex/base/error.h"
#include "proctex/mesh/mesh_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const char* kNames[] = {"f.obj", "f.ply", "f.off", "f.stl", "f.gltf", "f.glb"};
  if (size < 1) return 0;
  const char* name = kNames[data[0] % 6];
  const std::string_view bytes(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    const proctex::mesh::TriangleMesh mesh = proctex::mesh::load_mesh_from_memory(bytes, name);
    if (mesh.triangles.empty()) __builtin_trap();
    if (mesh.normals.size() != mesh.positions.size()) __builtin_trap();
    for (const auto& t : mesh.triangles)
      for (std::uint32_t v : t)
        if (v >= mesh.positions.size()) __builtin_trap();
    for (const auto& p : mesh.positions)
      if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2])) __builtin_trap();
  } catch (const proctex::UserError& e) {
    if (std::string_view(e.what()).rfind(name, 0) != 0) __builtin_trap();  // names the file
  }
  return 0;
}
