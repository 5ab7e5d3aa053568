// `proctex jobs list JOB.toml [--merge]` and `proctex jobs slurm JOB.toml [-o job.sbatch]` (docs/cluster.md):
// a job file's tasks as command lines, one per line (for GNU parallel or any runner), or as a
// Slurm batch script: a job array of the tasks (SLURM_ARRAY_TASK_ID the task, %M the cap on
// tasks at once) whose lowest task submits the merge of a tiled job, to run once every task
// has succeeded (--dependency=afterok on the array).
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>
#include <string>

#include "cli/commands.h"
#include "cli/job_file.h"
#include "proctex/base/atomic_file.h"
#include "proctex/base/error.h"

namespace proctex::cli {

namespace {

namespace fs = std::filesystem;

constexpr const char* kTaskVariable = "${SLURM_ARRAY_TASK_ID}";

// `word` for a POSIX shell: single-quoted, but for the Slurm variables ${SLURM_...} in it,
// which are left to expand (in double quotes).
std::string shell_word(const std::string& word) {
  std::string out;
  std::size_t at = 0;
  for (;;) {
    const std::size_t variable = word.find("${SLURM_", at);
    const std::size_t close = variable == std::string::npos ? std::string::npos : word.find('}', variable);
    const std::size_t plain_end = close == std::string::npos ? word.size() : variable;
    const std::string plain = word.substr(at, plain_end - at);
    if (!plain.empty() || (close == std::string::npos && out.empty())) {
      out += '\'';
      for (char c : plain) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
      out += '\'';
    }
    if (close == std::string::npos) break;
    out += "\"" + word.substr(variable, close + 1 - variable) + "\"";
    at = close + 1;
  }
  return out;
}

std::string command_line(const std::string& program, const std::vector<std::string>& args) {
  std::string line = shell_word(program);
  for (const std::string& a : args) line += " " + shell_word(a);
  return line;
}

// The proctex that runs the tasks: this one (the cluster's nodes share its path, as they share
// the job's directory).
std::string this_program() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("proctex") : self.string();
}

struct JobsArgs {
  std::string job, output;
  bool merge = false;  // list: the merge's command instead of the tasks'
};

void run_list(const JobsArgs& a) {
  const JobFile job = read_job_file(a.job);
  const std::string program = this_program();
  std::ostringstream out;
  const fs::path folder = fs::path(job.output).parent_path();
  const std::string mkdir = folder.empty() ? "" : "mkdir -p " + shell_word(folder.string()) + " && ";
  if (a.merge) {
    if (!job.tiled()) throw UserError(a.job + ": --merge: a job of frames has nothing to merge");
    out << "cd " << shell_word(job.directory.string()) << " && " << command_line(program, merge_arguments(job)) << "\n";
  }
  for (int t = 0; t < job.tasks && !a.merge; ++t)
    out << "cd " << shell_word(job.directory.string()) << " && " << mkdir
        << command_line(program, task_arguments(job, std::to_string(t), "0")) << "\n";
  std::fputs(out.str().c_str(), stdout);
}

std::string slurm_script(const JobFile& job) {
  const std::string program = this_program();
  const std::string dir = job.directory.string();
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "# proctex's " << job.command << " of " << job.input << " as a Slurm job array of " << job.tasks << " tasks\n"
    << "# (proctex jobs slurm). Submit with: sbatch THIS_FILE. Resubmit failed tasks only with\n"
    << "# sbatch --array=3,7 THIS_FILE: finished tasks are skipped (--skip-existing).\n"
    << "#SBATCH --job-name=" << job.name << "\n"
    << "#SBATCH --array=0-" << job.tasks - 1 << (job.max_running > 0 ? "%" + std::to_string(job.max_running) : "") << "\n"
    << "#SBATCH --cpus-per-task=" << job.cpus << "\n";
  if (!job.memory.empty()) s << "#SBATCH --mem=" << job.memory << "\n";
  if (!job.time.empty()) s << "#SBATCH --time=" << job.time << "\n";
  if (!job.partition.empty()) s << "#SBATCH --partition=" << job.partition << "\n";
  s << "#SBATCH --chdir=" << dir << "\n"
    << "#SBATCH --output=" << job.name << "_%A_%a.log\n"
    << "set -euo pipefail\n";
  if (job.tiled()) {
    s << "# The lowest task of this submission submits the merge, which runs once every task of the\n"
      << "# array has succeeded (with the tasks' memory: it holds the whole image).\n"
      << "if [ \"${SLURM_ARRAY_TASK_ID}\" = \"${SLURM_ARRAY_TASK_MIN:-0}\" ]; then\n"
      << "  sbatch --parsable --job-name=" << job.name << "-merge --dependency=afterok:${SLURM_ARRAY_JOB_ID} --chdir="
      << shell_word(dir) << " --output=" << job.name << "-merge_%j.log" << (job.partition.empty() ? "" : " --partition=" + job.partition)
      << (job.memory.empty() ? "" : " --mem=" + job.memory) << (job.time.empty() ? "" : " --time=" + job.time)
      << " --wrap=" << shell_word(command_line(program, merge_arguments(job))) << "\n"
      << "fi\n";
  }
  if (const fs::path folder = fs::path(job.output).parent_path(); !folder.empty()) s << "mkdir -p " << shell_word(folder.string()) << "\n";
  s << "exec " << command_line(program, task_arguments(job, kTaskVariable, "${SLURM_CPUS_PER_TASK:-0}")) << "\n";
  return s.str();
}

void run_slurm(const JobsArgs& a) {
  const JobFile job = read_job_file(a.job);
  const std::string script = slurm_script(job);
  if (a.output.empty()) {
    std::fputs(script.c_str(), stdout);
    return;
  }
  write_file_atomically(a.output, [&](const fs::path& temp) {
    std::FILE* f = std::fopen(temp.c_str(), "w");
    if (!f || std::fputs(script.c_str(), f) < 0 || std::fclose(f) != 0) throw UserError(a.output + ": cannot write");
    fs::permissions(temp, fs::perms::owner_exec | fs::perms::group_exec, fs::perm_options::add);
  });
  std::fprintf(stderr, "%s: a job array of %d tasks%s; submit with: sbatch %s\n", a.output.c_str(), job.tasks,
               job.tiled() ? " and their merge" : "", a.output.c_str());
}

}  // namespace

void add_jobs_command(CLI::App& app) {
  CLI::App* jobs = app.add_subcommand("jobs", "a render or bake split into tasks for a cluster (docs/cluster.md)");
  jobs->require_subcommand(1);
  auto list = std::make_shared<JobsArgs>();
  CLI::App* l = jobs->add_subcommand("list", "print the job's tasks, one command line each (for GNU parallel)");
  l->add_option("JOB", list->job, "the job file (.toml)")->required();
  l->add_flag("--merge", list->merge, "print the merge of a tiled job instead (run it once every task has succeeded)");
  l->callback([list] { run_list(*list); });
  auto slurm = std::make_shared<JobsArgs>();
  CLI::App* s = jobs->add_subcommand("slurm", "write the job as a Slurm batch script: a job array and, for tiles, their merge");
  s->add_option("JOB", slurm->job, "the job file (.toml)")->required();
  s->add_option("-o,--output", slurm->output, "the script to write (default: print it)");
  s->callback([slurm] { run_slurm(*slurm); });
}

}  // namespace proctex::cli
