// proctex-mesh-import: reads one mesh with Assimp in a process of its own and writes the merged
// mesh, or the error, to stdout (detail/mesh_message.h). mesh::load_mesh starts it, so that an
// assertion, a crash or a loop inside Assimp on a hostile file ends this process only.
//   proctex-mesh-import FILE            the file
//   proctex-mesh-import --stdin NAME    the bytes on stdin, in the format NAME's extension names
#include <unistd.h>

#include <cstdio>
#include <exception>
#include <iostream>
#include <iterator>
#include <string>

#include "proctex/base/error.h"
#include "proctex/mesh/detail/assimp_import.h"
#include "proctex/mesh/detail/mesh_message.h"

int main(int argc, char** argv) {
  using namespace proctex::mesh::detail;
  const bool from_stdin = argc == 3 && std::string(argv[1]) == "--stdin";
  if (argc != 2 && !from_stdin) {
    std::fprintf(stderr, "usage: proctex-mesh-import FILE | --stdin NAME (started by proctex, not by hand)\n");
    return 2;
  }
  const std::string name = argv[from_stdin ? 2 : 1];
  std::string bytes;
  if (from_stdin) bytes.assign(std::istreambuf_iterator<char>(std::cin), std::istreambuf_iterator<char>());
  try {
    // A read from memory needs a non-null pointer even for no bytes (the caller rejects those).
    const std::string_view memory = from_stdin ? std::string_view(bytes.data(), bytes.size()) : std::string_view();
    return send_mesh(STDOUT_FILENO, import_with_assimp(name, memory)) ? 0 : 1;
  } catch (const proctex::UserError& e) {
    return send_error(STDOUT_FILENO, e.what()) ? 0 : 1;
  } catch (const std::exception& e) {
    return send_error(STDOUT_FILENO, name + ": cannot read the mesh: " + one_line(e.what())) ? 0 : 1;
  }
}
