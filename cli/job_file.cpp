#include "cli/job_file.h"

#include <toml++/toml.h>

#include <cstdio>
#include <string_view>

#include "proctex/base/error.h"

namespace proctex::cli {

namespace {

namespace fs = std::filesystem;

class Reader {
 public:
  explicit Reader(const fs::path& path) : path_(path.string()) {}

  [[noreturn]] void fail(const toml::source_position& where, const std::string& key, const std::string& what) const {
    throw UserError(path_ + ":" + std::to_string(where.line) + ":" + std::to_string(where.column) + ": " + key + ": " + what);
  }
  [[noreturn]] void fail(const toml::node& node, const std::string& key, const std::string& what) const {
    fail(node.source().begin, key, what);
  }

  void check_keys(const toml::table& table, const std::string& prefix, std::initializer_list<std::string_view> known) const {
    for (const auto& [key, node] : table) {
      bool found = false;
      for (std::string_view k : known) found = found || key.str() == k;
      if (found) continue;
      std::string names;
      for (std::string_view k : known) names += (names.empty() ? "" : ", ") + std::string(k);
      fail(node, prefix + std::string(key.str()), "unknown key (known: " + names + ")");
    }
  }
  std::string text(const toml::node& node, const std::string& key) const {
    const auto value = node.value<std::string>();
    if (!value || value->empty()) fail(node, key, "expected a non-empty string");
    return *value;
  }
  long long integer(const toml::node& node, const std::string& key, long long lo, long long hi) const {
    const auto value = node.value<long long>();
    if (!node.is_integer() || !value || *value < lo || *value > hi)
      fail(node, key, "expected a whole number from " + std::to_string(lo) + " to " + std::to_string(hi));
    return *value;
  }

 private:
  std::string path_;
};

// Slurm's forms: a number of megabytes, or with a K/M/G/T suffix.
bool is_memory(const std::string& text) {
  std::size_t digits = 0;
  while (digits < text.size() && text[digits] >= '0' && text[digits] <= '9') ++digits;
  return digits > 0 && (digits == text.size() || (digits + 1 == text.size() && std::string_view("KMGTkmgt").find(text.back()) != std::string_view::npos));
}

// Slurm's [days-]hours:minutes:seconds, minutes, minutes:seconds and the like: digits, '-' and ':'.
bool is_time(const std::string& text) {
  return !text.empty() && text.find_first_not_of("0123456789:-") == std::string::npos && text.front() != ':' && text.back() != ':';
}

}  // namespace

std::string JobFile::part_path(const std::string& task) const {
  const fs::path out(output);
  return (out.parent_path() / (out.stem().string() + ".part_" + task + ".exr")).string();
}

JobFile read_job_file(const fs::path& path) {
  const Reader r(path);
  toml::table root;
  try {
    root = toml::parse_file(path.string());
  } catch (const toml::parse_error& e) {
    throw UserError(path.string() + ":" + std::to_string(e.source().begin.line) + ":" + std::to_string(e.source().begin.column) +
                    ": " + std::string(e.description()));
  }
  r.check_keys(root, "", {"name", "command", "input", "output", "args", "frames", "tiles", "tasks", "max_running", "resources"});
  JobFile job;
  job.directory = fs::absolute(path).parent_path().lexically_normal();
  job.name = path.stem().string();
  const auto required = [&](const char* key) -> const toml::node& {
    const toml::node* node = root.get(key);
    if (!node) throw UserError(path.string() + ": " + key + ": missing (docs/cluster.md lists a job file's keys)");
    return *node;
  };
  if (const toml::node* n = root.get("name")) job.name = r.text(*n, "name");
  if (job.name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_.-") != std::string::npos)
    r.fail(*root.get("name"), "name", "letters, digits, '_', '.' and '-' only (it names the job and its logs)");
  job.command = r.text(required("command"), "command");
  if (job.command != "render" && job.command != "bake") r.fail(required("command"), "command", "expected render or bake");
  job.input = r.text(required("input"), "input");
  if (!fs::is_regular_file(job.directory / job.input))
    r.fail(required("input"), "input", "file not found: '" + (job.directory / job.input).string() + "'");
  job.output = r.text(required("output"), "output");
  if (const toml::node* n = root.get("args")) {
    const toml::array* list = n->as_array();
    if (!list) r.fail(*n, "args", "expected an array of strings, e.g. [\"--spp\", \"4\"]");
    for (std::size_t i = 0; i < list->size(); ++i) {
      const std::string arg = r.text((*list)[i], "args[" + std::to_string(i) + "]");
      for (std::string_view own : {"-o", "--output", "--frames", "--task", "--tile", "--skip-existing", "--threads"})
        if (arg == own) r.fail((*list)[i], "args[" + std::to_string(i) + "]", arg + " is set by the job itself");
      job.args.push_back(arg);
    }
  }
  const toml::node* frames = root.get("frames");
  const toml::node* tiles = root.get("tiles");
  if (!frames == !tiles) throw UserError(path.string() + ": give either frames = \"A:B\" (a turntable) or tiles = N (one image)");
  if (frames) {
    if (job.command != "render") r.fail(*frames, "frames", "a turntable's frames are rendered: command = \"render\"");
    const std::string text = r.text(*frames, "frames");
    int used = 0;
    if (std::sscanf(text.c_str(), "%d:%d%n", &job.first_frame, &job.last_frame, &used) != 2 || used != static_cast<int>(text.size()) ||
        job.first_frame < 0 || job.last_frame <= job.first_frame)
      r.fail(*frames, "frames", "expected \"A:B\" with 0 <= A < B");
    job.tasks = job.last_frame - job.first_frame;
    if (const toml::node* n = root.get("tasks")) job.tasks = static_cast<int>(r.integer(*n, "tasks", 1, job.last_frame - job.first_frame));
  } else {
    job.tiles = static_cast<int>(r.integer(*tiles, "tiles", 1, 4096));
    if (root.get("tasks")) r.fail(*root.get("tasks"), "tasks", "a tiled job has one task per tile");
    job.tasks = job.tiles;
    if (fs::path(job.output).extension() != ".png" && fs::path(job.output).extension() != ".exr")
      r.fail(required("output"), "output", "the merged image is .png or .exr");
  }
  if (const toml::node* n = root.get("max_running")) job.max_running = static_cast<int>(r.integer(*n, "max_running", 0, 100000));
  if (const toml::node* n = root.get("resources")) {
    const toml::table* t = n->as_table();
    if (!t) r.fail(*n, "resources", "expected a table: [resources] cpus, memory, time, partition");
    r.check_keys(*t, "resources.", {"cpus", "memory", "time", "partition"});
    if (const toml::node* c = t->get("cpus")) job.cpus = static_cast<int>(r.integer(*c, "resources.cpus", 1, 4096));
    if (const toml::node* m = t->get("memory")) {
      job.memory = r.text(*m, "resources.memory");
      if (!is_memory(job.memory)) r.fail(*m, "resources.memory", "expected megabytes or a size such as \"8G\" (Slurm's --mem)");
    }
    if (const toml::node* m = t->get("time")) {
      job.time = r.text(*m, "resources.time");
      if (!is_time(job.time)) r.fail(*m, "resources.time", "expected a time such as \"01:30:00\" or \"1-00:00:00\" (Slurm's --time)");
    }
    if (const toml::node* p = t->get("partition")) job.partition = r.text(*p, "resources.partition");
  }
  return job;
}

std::vector<std::string> task_arguments(const JobFile& job, const std::string& task_text, const std::string& threads) {
  std::vector<std::string> out{job.command, job.input};
  out.insert(out.end(), job.args.begin(), job.args.end());
  if (job.tiled()) {
    out.insert(out.end(), {"--tile", task_text + "/" + std::to_string(job.tiles), "-o", job.part_path(task_text)});
  } else {
    out.insert(out.end(), {"--frames", std::to_string(job.first_frame) + ":" + std::to_string(job.last_frame), "--task",
                           task_text + "/" + std::to_string(job.tasks), "-o", job.output});
  }
  out.insert(out.end(), {"--threads", threads, "--skip-existing"});
  return out;
}

std::vector<std::string> merge_arguments(const JobFile& job) {
  std::vector<std::string> out{"merge"};
  for (int t = 0; t < job.tiles; ++t) out.push_back(job.part_path(std::to_string(t)));
  out.insert(out.end(), {"-o", job.output});
  return out;
}

}  // namespace proctex::cli
