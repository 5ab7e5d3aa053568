#include "cli/rd_job.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <span>
#include <toml++/toml.h>

#include "proctex/base/error.h"

namespace proctex::cli {
namespace {

namespace fs = std::filesystem;

constexpr std::string_view kKeys[] = {
    "model", "preset", "size", "mesh", "cells", "relax", "laplacian", "direction", "seed", "output",
    "retile", "colormap", "species", "range", "init", "dt", "boundary", "anisotropy", "diffusion_map",
    "reaction", "params", "stages", "strict"};
constexpr std::string_view kStageKeys[] = {"steps", "params", "freeze"};
constexpr std::string_view kFreezeKeys[] = {"species", "above", "below"};

class JobReader {
 public:
  explicit JobReader(std::string path) : path_(std::move(path)), directory_(fs::path(path_).parent_path()) {}

  [[noreturn]] void fail(const toml::source_position& where, const std::string& key, const std::string& what) const {
    throw UserError(path_ + ":" + std::to_string(where.line) + ":" + std::to_string(where.column) + ": " + key + ": " + what);
  }

  void check_keys(const toml::table& table, const std::string& prefix, std::span<const std::string_view> known) const {
    for (const auto& [name, value] : table) {
      if (std::find(known.begin(), known.end(), name.str()) != known.end()) continue;
      std::string list;
      for (std::string_view k : known) list += (list.empty() ? "" : ", ") + std::string(k);
      fail(name.source().begin, prefix + std::string(name.str()), "unknown key (known: " + list + ")");
    }
  }

  std::string text(const toml::node& node, const std::string& key) const {
    if (const auto* s = node.as_string()) return s->get();
    fail(node.source().begin, key, "expected a string");
  }
  std::string file(const toml::node& node, const std::string& key) const {
    const fs::path given(text(node, key));
    return (given.is_absolute() || given.empty() ? given : directory_ / given).lexically_normal().string();
  }
  double number(const toml::node& node, const std::string& key) const {
    if (const auto* i = node.as_integer()) return static_cast<double>(i->get());
    if (const auto* f = node.as_floating_point()) return f->get();
    fail(node.source().begin, key, "expected a number");
  }
  long long integer(const toml::node& node, const std::string& key, long long lo, long long hi) const {
    const auto* i = node.as_integer();
    if (!i) fail(node.source().begin, key, "expected a whole number");
    if (i->get() < lo || i->get() > hi)
      fail(node.source().begin, key, "must be from " + std::to_string(lo) + " to " + std::to_string(hi));
    return i->get();
  }
  std::string origin(const toml::source_position& where, const std::string& key) const {
    return path_ + ":" + std::to_string(where.line) + ":" + std::to_string(where.column) + ": " + key;
  }

  std::vector<std::string> params(const toml::node& node, const std::string& key, RdArgs& a) const {
    const toml::table* table = node.as_table();
    if (!table) fail(node.source().begin, key, "expected a table of NAME = number");
    std::vector<std::string> out;
    for (const auto& [name, value] : *table) {
      const std::string full = key + "." + std::string(name.str());
      a.origins.emplace(full, origin(name.source().begin, full));
      char buffer[64];
      std::snprintf(buffer, sizeof buffer, "%.9g", number(value, key + "." + std::string(name.str())));
      out.push_back(std::string(name.str()) + "=" + buffer);
    }
    return out;
  }

  RdArgs read() const {
    toml::table root;
    try {
      root = toml::parse_file(path_);
    } catch (const toml::parse_error& e) {
      throw UserError(path_ + ":" + std::to_string(e.source().begin.line) + ":" +
                      std::to_string(e.source().begin.column) + ": " + std::string(e.description()));
    }
    check_keys(root, "", kKeys);
    RdArgs a;
    a.job = path_;
    for (const auto& [name, value] : root) a.origins.emplace(std::string(name.str()), origin(name.source().begin, std::string(name.str())));
    auto get = [&](std::string_view key) { return root.get(key); };
    if (auto* n = get("model")) a.model = text(*n, "model");
    if (auto* n = get("preset")) a.preset = text(*n, "preset");
    if (auto* n = get("size")) a.size = text(*n, "size");
    if (auto* n = get("mesh")) a.mesh = file(*n, "mesh");
    if (auto* n = get("cells")) a.cells = static_cast<std::size_t>(integer(*n, "cells", 4, 1ll << 27));
    if (auto* n = get("relax")) a.relax = static_cast<int>(integer(*n, "relax", 0, 100000));
    if (auto* n = get("laplacian")) a.laplacian = text(*n, "laplacian");
    if (auto* n = get("direction")) {
      const std::string d = text(*n, "direction");
      a.direction = d.ends_with(".ptl") || d.ends_with(".ir") ? file(*n, "direction") : d;
    }
    if (auto* n = get("seed")) a.seed = static_cast<std::uint64_t>(integer(*n, "seed", 0, 1ll << 62));
    if (auto* n = get("output")) a.output = file(*n, "output");
    if (auto* n = get("retile")) a.retile = file(*n, "retile");
    if (auto* n = get("colormap")) a.colormap = text(*n, "colormap");
    if (auto* n = get("species")) a.species = text(*n, "species");
    if (auto* n = get("range")) a.range = text(*n, "range");
    if (auto* n = get("init")) {
      const std::string i = text(*n, "init");
      a.init = i == "random" || i == "spot" ? i : file(*n, "init");
    }
    if (auto* n = get("dt")) a.dt = static_cast<float>(number(*n, "dt"));
    if (auto* n = get("boundary")) a.boundary = text(*n, "boundary");
    if (auto* n = get("strict")) {
      if (!n->as_boolean()) fail(n->source().begin, "strict", "expected true or false");
      a.strict = n->as_boolean()->get();
    }
    if (auto* n = get("anisotropy")) {
      const toml::array* list = n->as_array();
      if (!list) fail(n->source().begin, "anisotropy", "expected an array of strings like \"2,1\" or \"b=2,1\"");
      for (std::size_t i = 0; i < list->size(); ++i) a.anisotropy.push_back(text((*list)[i], "anisotropy"));
    }
    if (auto* n = get("diffusion_map")) a.diffusion_map = file(*n, "diffusion_map");
    if (auto* n = get("reaction")) {
      const std::string r = text(*n, "reaction");
      a.reaction = r.ends_with(".ptl") || r.ends_with(".ir") ? file(*n, "reaction") : r;
    }
    if (auto* n = get("params")) a.params = params(*n, "params", a);
    if (auto* n = get("stages")) {
      const toml::array* list = n->as_array();
      if (!list || list->empty()) fail(n->source().begin, "stages", "expected one or more [[stages]]");
      for (std::size_t i = 0; i < list->size(); ++i) a.stages.push_back(stage((*list)[i], i, a));
    }
    if (a.output.empty()) fail(root.source().begin, "output", "missing: a job needs output = \"FILE\"");
    return a;
  }

  Stage stage(const toml::node& node, std::size_t index, RdArgs& a) const {
    const std::string prefix = "stages[" + std::to_string(index) + "]";
    const toml::table* table = node.as_table();
    if (!table) fail(node.source().begin, prefix, "expected a table ([[stages]])");
    check_keys(*table, prefix + ".", kStageKeys);
    Stage s;
    if (auto* n = table->get("steps")) s.steps = static_cast<int>(integer(*n, prefix + ".steps", 0, 100000000));
    if (auto* n = table->get("params")) s.params = params(*n, prefix + ".params", a);
    if (auto* n = table->get("freeze")) {
      const toml::table* f = n->as_table();
      if (!f) fail(n->source().begin, prefix + ".freeze", "expected { species = \"b\", below = 3.0 } (or above)");
      check_keys(*f, prefix + ".freeze.", kFreezeKeys);
      Freeze freeze;
      const toml::node* species = f->get("species");
      if (!species) fail(n->source().begin, prefix + ".freeze.species", "missing: which chemical decides");
      freeze.species = text(*species, prefix + ".freeze.species");
      const toml::node* above = f->get("above");
      const toml::node* below = f->get("below");
      if ((above != nullptr) == (below != nullptr))
        fail(n->source().begin, prefix + ".freeze", "give one of above = VALUE or below = VALUE");
      freeze.above = above != nullptr;
      freeze.threshold = static_cast<float>(number(above ? *above : *below, prefix + ".freeze." + (above ? "above" : "below")));
      s.freeze = freeze;
    }
    return s;
  }

 private:
  std::string path_;
  fs::path directory_;
};

}  // namespace

RdArgs read_rd_job(const std::string& path) {
  if (!fs::is_regular_file(path)) throw UserError(path + ": cannot open the job file");
  return JobReader(path).read();
}



UserError in_job_terms(const SettingError& error, const RdArgs& job) {
  if (job.job.empty()) return error;
  std::string key = error.option(), value = error.value();
  for (char& c : key)
    if (c == '-') c = '_';
  std::vector<std::string> keys{key};
  if (key == "param") {
    // "--param F=1e40" is params.F = 1e40, at the top or in a stage.
    std::string name = value.substr(0, value.find('='));
    if (name.size() >= 2 && name.front() == '\'' && name.back() == '\'') name = name.substr(1, name.size() - 2);
    const std::size_t equals = value.find('=');
    value = equals == std::string::npos ? "" : value.substr(equals + 1);  // "--param q": only the name
    keys = {"params." + name};
    for (std::size_t i = 0; i < job.stages.size(); ++i) keys.push_back("stages[" + std::to_string(i) + "].params." + name);
  }
  for (const std::string& k : keys)
    if (const auto it = job.origins.find(k); it != job.origins.end())
      return UserError(it->second + (value.empty() ? "" : " = " + value) + error.rest());
  return error;
}

}  // namespace proctex::cli
