#pragma once
// A job file (docs/cluster.md): one render or bake split into tasks that a cluster runs, for
// `proctex jobs list|slurm JOB.toml`.
//
//   name = "turntable"              # the scheduler's job name, and the logs' (default: the file's)
//   command = "render"              # render or bake
//   input = "scenes/vase.toml"      # the texture or scene; paths are relative to the job file
//   output = "frames/vase.png"      # frames: OUT_NNNN.png; tiles: the merged image
//   args = ["--spp", "4"]           # more options of the command
//   frames = "0:240"                # a turntable split into `tasks` slices (render only), or
//   tiles = 16                      # one image in 16 bands of rows, merged when all are done
//   tasks = 24                      # with frames: how many tasks (default: one per frame)
//   max_running = 8                 # at most this many tasks at once (Slurm's %M; 0: no cap)
//   [resources]                     # per task
//   cpus = 8
//   memory = "8G"                   # Slurm's --mem
//   time = "01:00:00"               # Slurm's --time
//   partition = "batch"             # optional
#include <filesystem>
#include <string>
#include <vector>

namespace proctex::cli {

struct JobFile {
  std::filesystem::path directory;  // the job file's (absolute): the tasks run there
  std::string name, command, input, output;
  std::vector<std::string> args;
  int first_frame = 0, last_frame = 0;  // frames [first, last), when frames are given
  int tiles = 0;                        // 0: a frames job
  int tasks = 1;
  int max_running = 0;
  int cpus = 1;
  std::string memory, time, partition;

  bool tiled() const { return tiles > 0; }
  // A task's part of a tiled job: beside the output, OUTPUT_STEM.part_I.exr (`task` is I, or the
  // shell variable that holds it).
  std::string part_path(const std::string& task) const;
};

// UserError naming the file, line and key for anything wrong or missing.
JobFile read_job_file(const std::filesystem::path& path);

// The proctex arguments of task `task` (after the program's name), with `task_text` in place of
// the task's number in --task/--tile (a number, or "$SLURM_ARRAY_TASK_ID" for a script), and
// `threads` for --threads.
std::vector<std::string> task_arguments(const JobFile& job, const std::string& task_text, const std::string& threads);

// The arguments of the merge of a tiled job.
std::vector<std::string> merge_arguments(const JobFile& job);

}  // namespace proctex::cli
