#include "proctex/glsl/glsl_library.h"

#include <utility>

namespace proctex::glsl {

bool Library::add(const std::string& name, std::string text) {
  if (!names_.insert(name).second) return false;
  entries_.push_back({name, std::move(text)});
  return true;
}

bool Library::has(const std::string& name) const { return names_.count(name) != 0; }

std::string Library::text() const {
  std::string out;
  for (const Entry& e : entries_) {
    if (!out.empty()) out += '\n';
    out += e.text;
    if (!e.text.empty() && e.text.back() != '\n') out += '\n';
  }
  return out;
}

std::vector<std::string> Library::names() const {
  std::vector<std::string> out;
  out.reserve(entries_.size());
  for (const Entry& e : entries_) out.push_back(e.name);
  return out;
}

}  // namespace proctex::glsl
