// The PTL conformance suite: every .ptl file under tests/lang is one test case. Its `//`
// annotations (README.md) say what must happen: the diagnostics it must produce, the colours at
// points (`at` / `expect`) and at baked pixels (`bake` / `expect pixel`), or a run-time error.
// Every evaluation runs on the scalar reference executor and on the batched executor (each
// instruction set the CPU has, the points all in one batch and one by one); those must agree
// bit for bit, and match the expectations within the tolerance. The program is also compiled
// without optimisation, which must give the same colours within the tolerance.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "proctex/base/cpu.h"
#include "proctex/base/diagnostic.h"
#include "proctex/base/error.h"
#include "proctex/texture/bake.h"
#include "proctex/texture/conventions.h"
#include "proctex/texture/parameters.h"
#include "proctex/texture/points.h"
#include "proctex/texture/texture.h"
#include "proctex/vm/parameter_values.h"

#ifndef PROCTEX_LANG_TEST_DIR
#error "PROCTEX_LANG_TEST_DIR must name the tests/lang directory"
#endif

namespace proctex {
namespace {

namespace fs = std::filesystem;
using Rgba = std::array<float, 4>;
using Expected = std::array<double, 4>;

// ---------------------------------------------------------------------------------------------
// Annotations

struct ExpectedDiagnostic {
  Severity severity = Severity::Error;
  std::optional<SourceLoc> loc;  // absent: any position
  std::string fragment;
  int line = 0;  // of the annotation
};

struct ExpectedPixel {
  int i = 0;
  int j = 0;
  Expected rgba{};
  int line = 0;
};

struct Spec {
  std::vector<std::array<float, 3>> at;
  std::vector<int> at_lines;
  std::vector<Expected> expect;
  std::vector<int> expect_lines;
  double abs_tolerance = 1e-5;
  double rel_tolerance = 1e-5;
  bool has_tolerance = false;
  std::vector<std::string> settings;
  std::optional<std::array<int, 2>> bake;  // width, height
  std::vector<ExpectedPixel> pixels;
  std::optional<Expected> every_pixel;  // `expect every pixel`: the colour of all pixels
  int every_pixel_line = 0;
  std::vector<ExpectedDiagnostic> diagnostics;
  std::optional<std::string> runtime_error;
  int runtime_error_line = 0;
  std::optional<std::uint64_t> max_iterations;
  std::optional<float> time;
  // `field: NAME=V...`: a surface field's value at each `at` point (one value: at every point).
  std::vector<texture::PointField> fields;
  std::vector<int> field_lines;
  int annotations = 0;
  std::vector<std::string> problems;  // malformed annotations and inconsistent combinations

  bool expects_errors() const {
    return std::any_of(diagnostics.begin(), diagnostics.end(),
                       [](const ExpectedDiagnostic& d) { return d.severity == Severity::Error; });
  }
};

std::string trim(std::string_view s) {
  std::size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return std::string(s.substr(b, e - b));
}

// Whitespace-separated numbers; nullopt unless there are exactly `count` of them, all valid.
std::optional<std::vector<double>> numbers(std::string_view text, std::size_t count) {
  std::istringstream in{std::string(text)};
  std::vector<double> values;
  std::string word;
  while (in >> word) {
    char* end = nullptr;
    const double v = std::strtod(word.c_str(), &end);
    if (end == word.c_str() || *end != '\0') return std::nullopt;
    values.push_back(v);
  }
  if (values.size() != count) return std::nullopt;
  return values;
}

std::optional<std::uint64_t> positive_integer(std::string_view text) {
  const std::string t = trim(text);
  if (t.empty() || !std::all_of(t.begin(), t.end(), [](char c) { return c >= '0' && c <= '9'; }))
    return std::nullopt;
  if (t.size() > 18) return std::nullopt;
  const std::uint64_t v = std::stoull(t);
  if (v == 0) return std::nullopt;
  return v;
}

// "LINE:COL: fragment" or "fragment".
std::optional<ExpectedDiagnostic> parse_diagnostic(std::string_view text, Severity severity) {
  ExpectedDiagnostic d;
  d.severity = severity;
  std::string t = trim(text);
  std::size_t pos = 0;
  auto digits = [&](std::uint32_t& out) {
    const std::size_t start = pos;
    while (pos < t.size() && t[pos] >= '0' && t[pos] <= '9') ++pos;
    if (pos == start || pos - start > 9) return false;
    out = static_cast<std::uint32_t>(std::stoul(t.substr(start, pos - start)));
    return true;
  };
  SourceLoc loc;
  if (!t.empty() && t[0] >= '0' && t[0] <= '9') {
    if (!digits(loc.line) || pos >= t.size() || t[pos] != ':') return std::nullopt;
    ++pos;
    if (!digits(loc.column) || pos >= t.size() || t[pos] != ':') return std::nullopt;
    ++pos;
    if (loc.line == 0 || loc.column == 0) return std::nullopt;
    d.loc = loc;
    t = trim(std::string_view(t).substr(pos));
  }
  if (t.empty()) return std::nullopt;
  d.fragment = t;
  return d;
}

// The keywords, longest first so that "expect pixel" is not read as "expect".
constexpr std::string_view kKeywords[] = {
    "expect runtime error", "expect every pixel", "expect warning", "expect error",
    "expect pixel", "expect",
    "max-iterations", "tolerance", "field", "bake", "time", "set", "at"};

Spec parse_spec(std::string_view source) {
  Spec spec;
  int line_no = 0;
  std::size_t start = 0;
  while (start <= source.size()) {
    std::size_t end = source.find('\n', start);
    if (end == std::string_view::npos) end = source.size();
    const std::string_view line = source.substr(start, end - start);
    start = end + 1;
    ++line_no;
    const std::size_t slashes = line.find("//");
    if (slashes == std::string_view::npos) continue;
    const std::string comment = trim(line.substr(slashes + 2));
    std::string_view keyword;
    for (std::string_view k : kKeywords) {
      if (comment.compare(0, k.size(), k) != 0) continue;
      const std::size_t after = k.size();
      // The keyword must be followed by ':' (optionally after spaces) to be an annotation.
      std::size_t p = after;
      while (p < comment.size() && comment[p] == ' ') ++p;
      if (p < comment.size() && comment[p] == ':') {
        keyword = k;
        break;
      }
    }
    const auto problem = [&](const std::string& what) {
      spec.problems.push_back("line " + std::to_string(line_no) + ": " + what + ": '" + comment + "'");
    };
    if (keyword.empty()) {
      // "expect <something>:" that is not a known form is a typo, not prose.
      if (comment.rfind("expect ", 0) == 0 && comment.find(':') != std::string::npos)
        problem("unknown annotation");
      continue;
    }
    ++spec.annotations;
    const std::string value = trim(std::string_view(comment).substr(comment.find(':') + 1));
    if (keyword == "at") {
      auto v = numbers(value, 3);
      if (!v) {
        problem("'at' needs three numbers x y z");
        continue;
      }
      spec.at.push_back({static_cast<float>((*v)[0]), static_cast<float>((*v)[1]),
                         static_cast<float>((*v)[2])});
      spec.at_lines.push_back(line_no);
    } else if (keyword == "expect") {
      auto v = numbers(value, 4);
      if (!v) {
        problem("'expect' needs four numbers r g b a");
        continue;
      }
      spec.expect.push_back({(*v)[0], (*v)[1], (*v)[2], (*v)[3]});
      spec.expect_lines.push_back(line_no);
    } else if (keyword == "tolerance") {
      auto one = numbers(value, 1);
      auto two = numbers(value, 2);
      if (spec.has_tolerance) problem("a second 'tolerance'");
      if (one && (*one)[0] >= 0.0) {
        spec.abs_tolerance = spec.rel_tolerance = (*one)[0];
      } else if (two && (*two)[0] >= 0.0 && (*two)[1] >= 0.0) {
        spec.abs_tolerance = (*two)[0];
        spec.rel_tolerance = (*two)[1];
      } else {
        problem("'tolerance' needs one number (absolute and relative) or two (absolute relative)");
      }
      spec.has_tolerance = true;
    } else if (keyword == "set") {
      if (value.find('=') == std::string::npos || value.front() == '=' || value.back() == '=') {
        problem("'set' needs NAME=VALUE");
        continue;
      }
      spec.settings.push_back(value);
    } else if (keyword == "bake") {
      const std::size_t x = value.find('x');
      std::optional<std::uint64_t> w, h;
      if (x != std::string::npos) {
        w = positive_integer(std::string_view(value).substr(0, x));
        h = positive_integer(std::string_view(value).substr(x + 1));
      }
      if (!w || !h || *w > 4096 || *h > 4096) {
        problem("'bake' needs WxH, e.g. 4x4");
        continue;
      }
      if (spec.bake) problem("a second 'bake'");
      spec.bake = std::array<int, 2>{static_cast<int>(*w), static_cast<int>(*h)};
    } else if (keyword == "expect pixel") {
      auto v = numbers(value, 6);
      if (!v || (*v)[0] != std::floor((*v)[0]) || (*v)[1] != std::floor((*v)[1]) || (*v)[0] < 0 ||
          (*v)[1] < 0) {
        problem("'expect pixel' needs i j r g b a (i, j whole numbers)");
        continue;
      }
      spec.pixels.push_back({static_cast<int>((*v)[0]), static_cast<int>((*v)[1]),
                             {(*v)[2], (*v)[3], (*v)[4], (*v)[5]}, line_no});
    } else if (keyword == "expect every pixel") {
      auto v = numbers(value, 4);
      if (!v) {
        problem("'expect every pixel' needs four numbers r g b a");
        continue;
      }
      if (spec.every_pixel) problem("a second 'expect every pixel'");
      spec.every_pixel = Expected{(*v)[0], (*v)[1], (*v)[2], (*v)[3]};
      spec.every_pixel_line = line_no;
    } else if (keyword == "expect error" || keyword == "expect warning") {
      auto d = parse_diagnostic(value, keyword == "expect error" ? Severity::Error : Severity::Warning);
      if (!d) {
        problem("'" + std::string(keyword) + "' needs [LINE:COL:] message fragment");
        continue;
      }
      d->line = line_no;
      spec.diagnostics.push_back(*d);
    } else if (keyword == "expect runtime error") {
      if (value.empty()) {
        problem("'expect runtime error' needs a message fragment");
        continue;
      }
      if (spec.runtime_error) problem("a second 'expect runtime error'");
      spec.runtime_error = value;
      spec.runtime_error_line = line_no;
    } else if (keyword == "max-iterations") {
      auto n = positive_integer(value);
      if (!n) {
        problem("'max-iterations' needs a positive whole number");
        continue;
      }
      spec.max_iterations = *n;
    } else if (keyword == "field") {
      const std::size_t equals = value.find('=');
      const std::string name = equals == std::string::npos ? "" : trim(value.substr(0, equals));
      std::vector<float> values;
      if (!name.empty()) {
        std::istringstream in(value.substr(equals + 1));
        std::string word;
        while (in >> word) {
          char* end = nullptr;
          const float v = std::strtof(word.c_str(), &end);
          if (end == word.c_str() || *end != '\0') {
            values.clear();
            break;
          }
          values.push_back(v);
        }
      }
      if (values.empty()) {
        problem("'field' needs NAME=VALUE... (one value, or one per 'at' point)");
        continue;
      }
      for (const texture::PointField& f : spec.fields)
        if (f.name == name) problem("a second 'field' " + name);
      spec.fields.push_back({name, std::move(values)});
      spec.field_lines.push_back(line_no);
    } else if (keyword == "time") {
      auto v = numbers(value, 1);
      if (!v) {
        problem("'time' needs one number");
        continue;
      }
      spec.time = static_cast<float>((*v)[0]);
    }
  }

  // Combinations.
  if (spec.annotations == 0) spec.problems.push_back("the file has no annotations: nothing is tested");
  const bool evaluates = !spec.at.empty() || !spec.expect.empty() || spec.bake ||
                         !spec.pixels.empty() || spec.every_pixel || spec.runtime_error;
  if (spec.expects_errors() && (evaluates || !spec.settings.empty() || spec.time))
    spec.problems.push_back("a file that must not compile cannot have evaluation annotations");
  if (spec.runtime_error) {
    if (!spec.expect.empty())
      spec.problems.push_back("'expect runtime error' and 'expect' exclude each other");
  } else if (!spec.at.empty() && spec.expect.size() != spec.at.size()) {
    spec.problems.push_back(std::to_string(spec.at.size()) + " 'at' lines but " +
                            std::to_string(spec.expect.size()) + " 'expect' lines");
  } else if (spec.at.empty() && spec.expect.size() > 1) {
    spec.problems.push_back("several 'expect' lines need as many 'at' lines");
  }
  if (spec.bake && spec.pixels.empty() && !spec.every_pixel)
    spec.problems.push_back("'bake' without any 'expect pixel' or 'expect every pixel'");
  if (!spec.bake && (!spec.pixels.empty() || spec.every_pixel))
    spec.problems.push_back("'expect pixel' or 'expect every pixel' without 'bake'");
  if (spec.bake) {
    for (const ExpectedPixel& p : spec.pixels)
      if (p.i >= (*spec.bake)[0] || p.j >= (*spec.bake)[1])
        spec.problems.push_back("line " + std::to_string(p.line) + ": pixel outside the bake");
  }
  if (!evaluates && spec.diagnostics.empty() && spec.annotations > 0)
    spec.problems.push_back("the annotations check nothing (no expect, expect pixel, expect error, "
                            "expect warning or expect runtime error)");
  if (!spec.fields.empty() && (spec.expects_errors() || spec.bake))
    spec.problems.push_back("'field' applies to 'at' points only (not to bakes or error files)");
  if ((spec.runtime_error || !spec.expect.empty()) && spec.at.empty()) {
    spec.at.push_back({0.0f, 0.0f, 0.0f});  // the default point
    spec.at_lines.push_back(0);
  }
  for (std::size_t k = 0; k < spec.fields.size(); ++k) {
    std::vector<float>& values = spec.fields[k].values;
    if (values.size() == 1 && spec.at.size() > 1) values.assign(spec.at.size(), values[0]);
    if (values.size() != spec.at.size())
      spec.problems.push_back("line " + std::to_string(spec.field_lines[k]) + ": field '" +
                              spec.fields[k].name + "' has " + std::to_string(values.size()) +
                              " values for " + std::to_string(spec.at.size()) + " 'at' points");
  }
  return spec;
}

// ---------------------------------------------------------------------------------------------
// Checks

std::string rgba_text(const Rgba& c) {
  std::ostringstream out;
  out.precision(9);
  out << c[0] << ' ' << c[1] << ' ' << c[2] << ' ' << c[3];
  return out.str();
}

std::string expected_text(const Expected& c) {
  std::ostringstream out;
  out.precision(9);
  out << c[0] << ' ' << c[1] << ' ' << c[2] << ' ' << c[3];
  return out.str();
}

bool same_bits(float a, float b) {
  if (std::isnan(a) && std::isnan(b)) return true;  // a NaN's sign and payload are not specified
  return std::bit_cast<std::uint32_t>(a) == std::bit_cast<std::uint32_t>(b);
}

bool same_bits(const Rgba& a, const Rgba& b) {
  for (int c = 0; c < 4; ++c)
    if (!same_bits(a[static_cast<std::size_t>(c)], b[static_cast<std::size_t>(c)])) return false;
  return true;
}

bool within(double got, double want, const Spec& spec) {
  if (std::isnan(want)) return std::isnan(got);
  if (std::isinf(want)) return got == want;
  if (!std::isfinite(got)) return false;
  return std::fabs(got - want) <= spec.abs_tolerance + spec.rel_tolerance * std::fabs(want);
}

bool within(const Rgba& got, const Expected& want, const Spec& spec) {
  for (std::size_t c = 0; c < 4; ++c)
    if (!within(got[c], want[c], spec)) return false;
  return true;
}

// Each expected diagnostic matched to a distinct actual one (bipartite matching); returns the
// indices of expectations left unmatched.
std::vector<std::size_t> match_diagnostics(const std::vector<ExpectedDiagnostic>& wanted,
                                           const std::vector<Diagnostic>& got,
                                           std::vector<bool>& got_used) {
  auto fits = [&](const ExpectedDiagnostic& w, const Diagnostic& d) {
    if (w.severity != d.severity) return false;
    if (w.loc && (w.loc->line != d.loc.line || w.loc->column != d.loc.column)) return false;
    return d.message.find(w.fragment) != std::string::npos;
  };
  std::vector<int> owner(got.size(), -1);
  std::function<bool(std::size_t, std::vector<bool>&)> augment = [&](std::size_t w,
                                                                      std::vector<bool>& seen) {
    for (std::size_t g = 0; g < got.size(); ++g) {
      if (seen[g] || !fits(wanted[w], got[g])) continue;
      seen[g] = true;
      if (owner[g] < 0 || augment(static_cast<std::size_t>(owner[g]), seen)) {
        owner[g] = static_cast<int>(w);
        return true;
      }
    }
    return false;
  };
  std::vector<std::size_t> unmatched;
  for (std::size_t w = 0; w < wanted.size(); ++w) {
    std::vector<bool> seen(got.size(), false);
    if (!augment(w, seen)) unmatched.push_back(w);
  }
  got_used.assign(got.size(), false);
  for (std::size_t g = 0; g < got.size(); ++g) got_used[g] = owner[g] >= 0;
  return unmatched;
}

std::string describe(const ExpectedDiagnostic& d) {
  std::string s = d.severity == Severity::Error ? "error" : "warning";
  if (d.loc) s += " at " + std::to_string(d.loc->line) + ":" + std::to_string(d.loc->column);
  return s + " containing '" + d.fragment + "' (annotation line " + std::to_string(d.line) + ")";
}

// The instruction sets to run the batched executor on: every one this CPU supports.
std::vector<Isa> isas() {
  std::vector<Isa> list;
  const Isa saved = active_isa();
  for (Isa isa : {Isa::Generic, Isa::Avx2, Isa::Avx512}) {
    const Isa got = set_active_isa(isa);
    if (std::find(list.begin(), list.end(), got) == list.end()) list.push_back(got);
  }
  set_active_isa(saved);
  return list;
}

struct IsaGuard {
  Isa saved = active_isa();
  ~IsaGuard() { set_active_isa(saved); }
};

// As `proctex bake` makes them: the tools' uniforms bound for a bake's frame, then the settings.
vm::ParameterValues parameters_for(const texture::Texture& tex, const Spec& spec) {
  vm::ParameterValues values(tex.executable());
  texture::FrameInputs frame;
  if (spec.bake) frame.width = (*spec.bake)[0], frame.height = (*spec.bake)[1];
  if (spec.time) frame.time = *spec.time;
  texture::bind_conventions(values, frame);
  texture::apply_settings(values, spec.settings);
  return values;
}

// Options for evaluating spec.at, or only spec.at[*only] (whose field values it picks out).
texture::PointOptions point_options(const Spec& spec, bool reference,
                                    std::optional<std::size_t> only = std::nullopt) {
  texture::PointOptions o;
  o.threads = 1;
  o.reference = reference;
  o.fields = spec.fields;
  if (only)
    for (texture::PointField& field : o.fields) field.values = {field.values[*only]};
  if (spec.time) o.time = *spec.time;
  if (spec.max_iterations) o.max_iterations = *spec.max_iterations;
  return o;
}

texture::BakeOptions bake_options(const Spec& spec, bool reference) {
  texture::BakeOptions o;
  o.width = (*spec.bake)[0];
  o.height = (*spec.bake)[1];
  o.threads = 1;
  o.reference = reference;
  if (spec.time) o.time = *spec.time;
  if (spec.max_iterations) o.max_iterations = *spec.max_iterations;
  return o;
}

// Runs `f`; returns the UserError's message, or nullopt when it does not throw one.
template <typename F>
std::optional<std::string> user_error_of(F&& f) {
  try {
    f();
  } catch (const UserError& e) {
    return std::string(e.what());
  }
  return std::nullopt;
}

void check_runtime_error(const std::string& where, const texture::Texture& tex, const Spec& spec) {
  const vm::ParameterValues values = parameters_for(tex, spec);
  const std::string& fragment = *spec.runtime_error;
  auto check = [&](const std::string& what, const std::optional<std::string>& message) {
    if (!message) {
      ADD_FAILURE() << where << ": " << what << " did not throw a UserError containing '"
                    << fragment << "'";
    } else if (message->find(fragment) == std::string::npos) {
      ADD_FAILURE() << where << ": " << what << " threw '" << *message << "', without '" << fragment
                    << "'";
    }
  };
  check("the reference executor", user_error_of([&] {
          texture::evaluate_points(tex, values, spec.at, point_options(spec, true));
        }));
  IsaGuard guard;
  for (Isa isa : isas()) {
    set_active_isa(isa);
    check("the batched executor (" + std::string(isa_name(isa)) + ")", user_error_of([&] {
            texture::evaluate_points(tex, values, spec.at, point_options(spec, false));
          }));
  }
}

// Evaluates the points on every executor; returns the reference colours (empty on failure).
std::vector<Rgba> evaluate_everywhere(const std::string& where, const texture::Texture& tex,
                                      const Spec& spec) {
  const vm::ParameterValues values = parameters_for(tex, spec);
  std::vector<Rgba> reference;
  try {
    reference = texture::evaluate_points(tex, values, spec.at, point_options(spec, true));
  } catch (const UserError& e) {
    ADD_FAILURE() << where << ": the reference executor threw: " << e.what();
    return {};
  }
  IsaGuard guard;
  for (Isa isa : isas()) {
    set_active_isa(isa);
    const std::string name = "batched (" + std::string(isa_name(isa)) + ")";
    std::vector<Rgba> batched;
    try {
      batched = texture::evaluate_points(tex, values, spec.at, point_options(spec, false));
    } catch (const UserError& e) {
      ADD_FAILURE() << where << ": the " << name << " executor threw: " << e.what();
      continue;
    }
    for (std::size_t k = 0; k < spec.at.size(); ++k) {
      if (!same_bits(batched[k], reference[k]))
        ADD_FAILURE() << where << ":" << spec.at_lines[k] << ": at point " << k << " the " << name
                      << " executor gives " << rgba_text(batched[k]) << ", the reference "
                      << rgba_text(reference[k]) << " (must agree bit for bit)";
    }
    if (spec.at.size() < 2) continue;
    // Each point alone in its batch: the other lanes must not influence it.
    for (std::size_t k = 0; k < spec.at.size(); ++k) {
      const std::vector<Rgba> alone =
          texture::evaluate_points(tex, values, {spec.at[k]}, point_options(spec, false, k));
      if (!same_bits(alone[0], reference[k]))
        ADD_FAILURE() << where << ":" << spec.at_lines[k] << ": at point " << k << " evaluated alone the "
                      << name << " executor gives " << rgba_text(alone[0]) << ", in the batch "
                      << rgba_text(reference[k]);
    }
  }
  return reference;
}

void check_points(const std::string& where, const std::vector<Rgba>& got, const Spec& spec,
                  const std::string& what) {
  for (std::size_t k = 0; k < got.size() && k < spec.expect.size(); ++k) {
    if (!within(got[k], spec.expect[k], spec)) {
      const auto& p = spec.at[k];
      ADD_FAILURE() << where << ":" << spec.expect_lines[k] << ": at " << p[0] << ' ' << p[1] << ' '
                    << p[2] << " expected " << expected_text(spec.expect[k]) << ", got "
                    << rgba_text(got[k]) << what;
    }
  }
}

void check_bake(const std::string& where, const texture::Texture& tex, const Spec& spec) {
  const vm::ParameterValues values = parameters_for(tex, spec);
  image::Image reference;
  try {
    reference = texture::bake(tex, values, bake_options(spec, true));
  } catch (const UserError& e) {
    ADD_FAILURE() << where << ": baking on the reference executor threw: " << e.what();
    return;
  }
  ASSERT_EQ(reference.channels, 4);
  IsaGuard guard;
  const std::vector<Isa> list = isas();
  // Every instruction set on one thread, then the best one split over three threads.
  for (std::size_t run = 0; run <= list.size(); ++run) {
    const Isa isa = run < list.size() ? list[run] : list.back();
    set_active_isa(isa);
    texture::BakeOptions options = bake_options(spec, false);
    if (run == list.size()) options.threads = 3;
    image::Image batched;
    try {
      batched = texture::bake(tex, values, options);
    } catch (const UserError& e) {
      ADD_FAILURE() << where << ": baking on the batched executor threw: " << e.what();
      continue;
    }
    std::size_t differing = 0;
    std::size_t first = 0;
    for (std::size_t k = 0; k < reference.pixels.size(); ++k) {
      if (!same_bits(batched.pixels[k], reference.pixels[k])) {
        if (differing++ == 0) first = k;
      }
    }
    if (differing > 0) {
      const std::size_t pixel = first / 4;
      ADD_FAILURE() << where << ": the batched (" << isa_name(isa) << ", " << options.threads
                    << " threads) bake differs from the reference in "
                    << differing << " channel values; the first at pixel "
                    << pixel % static_cast<std::size_t>(reference.width) << ' '
                    << pixel / static_cast<std::size_t>(reference.width) << " channel " << first % 4
                    << ": " << batched.pixels[first] << " vs " << reference.pixels[first];
    }
  }
  if (spec.every_pixel) {
    int wrong = 0;
    for (int j = 0; j < reference.height; ++j) {
      for (int i = 0; i < reference.width; ++i) {
        const Rgba got{reference.at(i, j, 0), reference.at(i, j, 1), reference.at(i, j, 2),
                       reference.at(i, j, 3)};
        if (within(got, *spec.every_pixel, spec)) continue;
        if (++wrong <= 3)
          ADD_FAILURE() << where << ":" << spec.every_pixel_line << ": pixel " << i << ' ' << j
                        << " expected " << expected_text(*spec.every_pixel) << ", got "
                        << rgba_text(got);
      }
    }
    if (wrong > 3)
      ADD_FAILURE() << where << ":" << spec.every_pixel_line << ": " << wrong << " pixels in all differ";
  }
  for (const ExpectedPixel& p : spec.pixels) {
    const Rgba got{reference.at(p.i, p.j, 0), reference.at(p.i, p.j, 1), reference.at(p.i, p.j, 2),
                   reference.at(p.i, p.j, 3)};
    if (!within(got, p.rgba, spec))
      ADD_FAILURE() << where << ":" << p.line << ": pixel " << p.i << ' ' << p.j << " expected "
                    << expected_text(p.rgba) << ", got " << rgba_text(got);
  }
}

// ---------------------------------------------------------------------------------------------
// The test cases

struct Case {
  std::string path;      // absolute
  std::string relative;  // to tests/lang, for messages
  std::string name;      // gtest-safe
};

// The directory of the programs: PROCTEX_LANG_TEST_DIR, unless the environment variable
// PTL_CONFORMANCE_DIR names another (to check the suite itself, e.g. on mutated copies).
fs::path test_root() {
  const char* dir = std::getenv("PTL_CONFORMANCE_DIR");
  return fs::path(dir && *dir ? dir : PROCTEX_LANG_TEST_DIR);
}

std::vector<Case> find_cases() {
  std::vector<Case> cases;
  const fs::path root = test_root();
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(root, ec); !ec && it != fs::recursive_directory_iterator();
       it.increment(ec)) {
    if (!it->is_regular_file() || it->path().extension() != ".ptl") continue;
    Case c;
    c.path = it->path().string();
    c.relative = fs::relative(it->path(), root).generic_string();
    std::string stem = c.relative.substr(0, c.relative.size() - 4);
    for (char& ch : stem)
      if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
    c.name = stem;
    cases.push_back(std::move(c));
  }
  std::sort(cases.begin(), cases.end(), [](const Case& a, const Case& b) { return a.name < b.name; });
  return cases;
}

// gtest prints a parameter of a failing test with this.
void PrintTo(const Case& c, std::ostream* out) { *out << c.relative; }

const std::vector<Case>& all_cases() {
  static const std::vector<Case> cases = find_cases();
  return cases;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void run_case(const Case& c) {
  const std::string source = read_file(c.path);
  const std::string& where = c.relative;
  const Spec spec = parse_spec(source);
  for (const std::string& p : spec.problems) ADD_FAILURE() << where << ": malformed: " << p;
  if (!spec.problems.empty()) return;

  const texture::CompileResult result = texture::Texture::compile(source, c.relative);
  std::vector<bool> used;
  const std::vector<std::size_t> unmatched = match_diagnostics(spec.diagnostics, result.diagnostics, used);
  for (std::size_t w : unmatched)
    ADD_FAILURE() << where << ": expected " << describe(spec.diagnostics[w]) << "; the compiler said:\n"
                  << (result.diagnostics.empty() ? std::string("(nothing)\n") : result.formatted());

  if (spec.expects_errors()) {
    if (result.texture)
      ADD_FAILURE() << where << ": the program must not compile, but it did";
    return;
  }
  if (!result.texture) {
    ADD_FAILURE() << where << ": the program does not compile:\n" << result.formatted();
    return;
  }
  for (std::size_t g = 0; g < result.diagnostics.size(); ++g) {
    if (!used[g])
      ADD_FAILURE() << where << ": unexpected diagnostic: "
                    << format_diagnostic(result.diagnostics[g], c.relative, source);
  }
  const texture::Texture& tex = *result.texture;

  if (spec.runtime_error) {
    check_runtime_error(where, tex, spec);
    return;
  }
  if (!spec.at.empty()) {
    const std::vector<Rgba> got = evaluate_everywhere(where, tex, spec);
    check_points(where, got, spec, "");
    // Without optimisation (no constant folding, no dead-code removal) the colours are the same.
    texture::CompileOptions plain;
    plain.optimize = false;
    const texture::CompileResult unoptimised = texture::Texture::compile(source, c.relative, plain);
    if (!unoptimised.texture) {
      ADD_FAILURE() << where << ": the program does not compile without optimisation:\n"
                    << unoptimised.formatted();
    } else {
      const vm::ParameterValues values = parameters_for(*unoptimised.texture, spec);
      try {
        check_points(where,
                     texture::evaluate_points(*unoptimised.texture, values, spec.at,
                                              point_options(spec, true)),
                     spec, " (compiled without optimisation)");
      } catch (const UserError& e) {
        ADD_FAILURE() << where << ": without optimisation the evaluation threw: " << e.what();
      }
    }
  }
  if (spec.bake) check_bake(where, tex, spec);
}

class Conformance : public ::testing::TestWithParam<Case> {};

TEST_P(Conformance, Program) { run_case(GetParam()); }

INSTANTIATE_TEST_SUITE_P(Ptl, Conformance, ::testing::ValuesIn(all_cases()),
                         [](const ::testing::TestParamInfo<Case>& param) { return param.param.name; });

// The suite itself: it finds its files, and its annotation parser rejects what it should.

TEST(ConformanceSuite, FindsTheTestPrograms) {
  EXPECT_GE(all_cases().size(), 150u) << "looked in " << test_root();
  std::vector<std::string> names;
  for (const Case& c : all_cases()) names.push_back(c.name);
  EXPECT_EQ(std::adjacent_find(names.begin(), names.end()), names.end())
      << "two files map to the same test name";
}

TEST(ConformanceSuite, ParsesAnnotations) {
  const Spec s = parse_spec(
      "void main() { gl_FragColor = vec4(1.0); }\n"
      "// at: 1 2 3\n// expect: 1 1 1 1\n// at:4 5 6\n// expect: 0.5 nan inf -1e-3\n"
      "// tolerance: 1e-3\n// set: A=1,2\n// time: 2.5\n// max-iterations: 10\n// field: b=0.5 -1\n"
      "// bake: 4x2\n// expect pixel: 3 1 0 0 0 1\n"
      "// expect warning: 3:4: unused\n// expect error: no main\n");
  EXPECT_EQ(s.at.size(), 2u);
  EXPECT_EQ(s.expect.size(), 2u);
  EXPECT_TRUE(std::isnan(s.expect[1][1]));
  EXPECT_DOUBLE_EQ(s.abs_tolerance, 1e-3);
  EXPECT_EQ(s.settings, std::vector<std::string>{"A=1,2"});
  EXPECT_EQ(s.time, 2.5f);
  EXPECT_EQ(s.max_iterations, 10u);
  ASSERT_EQ(s.fields.size(), 1u);
  EXPECT_EQ(s.fields[0].name, "b");
  EXPECT_EQ(s.fields[0].values, (std::vector<float>{0.5f, -1.0f}));
  ASSERT_TRUE(s.bake);
  EXPECT_EQ((*s.bake)[0], 4);
  EXPECT_EQ((*s.bake)[1], 2);
  ASSERT_EQ(s.pixels.size(), 1u);
  ASSERT_EQ(s.diagnostics.size(), 2u);
  EXPECT_EQ(s.diagnostics[0].loc->line, 3u);
  EXPECT_EQ(s.diagnostics[0].loc->column, 4u);
  EXPECT_FALSE(s.diagnostics[1].loc);
  EXPECT_EQ(s.diagnostics[1].fragment, "no main");
  // An error file with evaluations is inconsistent; that is reported, as problems.
  EXPECT_FALSE(s.problems.empty());
}

TEST(ConformanceSuite, RejectsMalformedAnnotations) {
  const char* bad[] = {
      "void main() {}\n",                                    // no annotation at all
      "// at: 1 2\n// expect: 0 0 0 0\n",                    // two coordinates
      "// expect: 0 0 0\n",                                  // three channels
      "// expect: 0 0 zero 0\n",                             // not a number
      "// at: 0 0 0\n// at: 1 1 1\n// expect: 0 0 0 0\n",    // at without expect
      "// expect colour: 0 0 0 0\n",                         // unknown form
      "// expect error: 3: message\n",                       // half a position
      "// expect error:\n",                                  // no fragment
      "// bake: 4\n// expect pixel: 0 0 0 0 0 0\n",          // no height
      "// bake: 4x4\n",                                      // nothing to check on the bake
      "// bake: 2x2\n// expect pixel: 2 0 0 0 0 0\n",        // outside the image
      "// expect pixel: 0 0 0 0 0 0\n",                      // no bake
      "// expect every pixel: 1 1 1 1\n",                    // no bake
      "// bake: 2x2\n// expect every pixel: 1 1 1\n",        // three channels
      "// set: A\n// expect: 0 0 0 0\n",                     // no value
      "// tolerance: 1e-3\n",                                // checks nothing
      "// max-iterations: -3\n// expect: 0 0 0 0\n",         // not positive
      "// expect runtime error: loop\n// expect: 0 0 0 0\n", // both
      "// field: b\n// expect: 0 0 0 0\n",                 // no value
      "// field: b=x\n// expect: 0 0 0 0\n",               // not a number
      "// field: b=1 2\n// expect: 0 0 0 0\n",             // two values for one point
      "// field: b=1\n// bake: 2x2\n// expect every pixel: 0 0 0 1\n",  // fields on a bake
  };
  for (const char* text : bad) EXPECT_FALSE(parse_spec(text).problems.empty()) << text;
  EXPECT_TRUE(parse_spec("// expect: 0 0 0 0\n").problems.empty());
  EXPECT_TRUE(parse_spec("// at: 0 0 0\n// at: 1 1 1\n// expect: 0 0 0 0\n// expect: 0 0 0 0\n"
                         "// field: b=1\n// field: a=1 2\n")
                  .problems.empty());
  EXPECT_TRUE(parse_spec("// bake: 2x2\n// expect every pixel: 0 0 0 1\n").problems.empty());
  EXPECT_TRUE(parse_spec("// expect error: 1:2: x\n").problems.empty());
  EXPECT_TRUE(parse_spec("// a comment at: the end\n// expect: 1 1 1 1").problems.empty());
}

}  // namespace
}  // namespace proctex
