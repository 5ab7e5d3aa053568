#pragma once
// Where proctex finds the files it loads or starts at run time (the OpenImageIO module for JPEG
// and TIFF, the mesh import helper) in every layout it runs from: the build tree, an installed
// prefix (P/bin/proctex beside P/lib/proctex/), a program linking the installed static libraries,
// or the Python extension in site-packages (its files installed beside it).
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace proctex {

// The directory, relative to an installed program's (bin/), that holds the companion files:
// "../lib/proctex" for the usual layout (set by the build from CMAKE_INSTALL_LIBDIR).
std::string_view companion_install_dir();

// The places to look for the companion file `name`, in order:
//   1. $PROCTEX_COMPANION_DIR/name, when the variable is set (a program installed elsewhere);
//   2. beside the binary that holds this code (the running program or a shared object such as
//      the Python extension), and in its companion_install_dir();
//   3. the same for the running program (/proc/self/exe), when that is another binary;
//   4. `built`, the path the build gave the file, when not empty.
// Candidates that do not exist are kept: callers report the list when none is found.
std::vector<std::filesystem::path> companion_candidates(std::string_view name,
                                                        const std::filesystem::path& built);

// The first candidate that is a regular file; nothing when none is.
std::optional<std::filesystem::path> find_companion(std::string_view name,
                                                    const std::filesystem::path& built);

// "cannot ...: NAME was not found (...); looked in:" and the candidates, one per line: the
// message for a missing companion file, after `what` ("cannot import meshes").
std::string missing_companion_message(std::string_view what, std::string_view name,
                                      const std::filesystem::path& built);

}  // namespace proctex
