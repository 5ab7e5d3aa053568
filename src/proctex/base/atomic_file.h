#pragma once
// Writing output files so that a failure never leaves a half-written file behind: the content
// goes to a temporary file beside the target, which is renamed over the target only on success.
#include <filesystem>
#include <functional>

namespace proctex {

// Calls write(temp_path) to produce the file, then renames temp_path to `path`. If write throws
// or the rename fails, the temporary file is removed and the error is rethrown (a UserError
// naming `path` when the directory is not writable). The temporary name keeps the target's
// extension, so writers that choose a format by extension work unchanged.
void write_file_atomically(const std::filesystem::path& path,
                           const std::function<void(const std::filesystem::path&)>& write);

// For programs: on SIGTERM, SIGINT or SIGHUP (what a scheduler sends a task it cancels or that
// runs out of time, before SIGKILL), the temporary files being written are removed, then the
// signal takes its default course. A SIGKILL can leave one (a hidden .NAME.tmpPID_N file beside
// the target); the target itself is never half-written either way.
void remove_temporary_files_on_termination();

}  // namespace proctex
