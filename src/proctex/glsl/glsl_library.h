#pragma once
// A GLSL library under construction: named definitions (functions, structs, const tables), each
// emitted once, in the order in which they were first added. Whoever adds a definition adds the
// ones it uses first, so that text() is valid GLSL in one pass (GLSL needs a function declared
// before its first call).
#include <cstddef>
#include <string>
#include <unordered_set>
#include <vector>

namespace proctex::glsl {

class Library {
 public:
  // Adds `text` under `name` unless a definition of that name is already there; returns false
  // when it was (and then `text` is dropped).
  bool add(const std::string& name, std::string text);
  bool has(const std::string& name) const;
  // All definitions, in order, separated by blank lines.
  std::string text() const;
  // The names, in order (for tests and diagnostics).
  std::vector<std::string> names() const;
  std::size_t size() const { return entries_.size(); }

 private:
  struct Entry {
    std::string name;
    std::string text;
  };
  std::vector<Entry> entries_;
  std::unordered_set<std::string> names_;
};

}  // namespace proctex::glsl
