#include "cli/noise_options.h"

#include <charconv>
#include <cmath>

#include "proctex/base/error.h"

namespace proctex::cli {
namespace {

bool parse_int(const std::string& s, int& out) {
  auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && ptr == s.data() + s.size();
}

bool parse_float(const std::string& s, float& out) {
  auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && ptr == s.data() + s.size() && std::isfinite(out);
}

}  // namespace

Size parse_size(const std::string& option, const std::string& text) {
  const auto x = text.find('x');
  Size size{0, 0};
  if (x == std::string::npos || !parse_int(text.substr(0, x), size.width) ||
      !parse_int(text.substr(x + 1), size.height)) {
    throw UserError(option + " '" + text + "': expected WIDTHxHEIGHT, e.g. 512x512");
  }
  if (size.width < 1 || size.height < 1 || size.width > 16384 || size.height > 16384) {
    throw UserError(option + " '" + text + "': width and height must be between 1 and 16384");
  }
  return size;
}

std::vector<float> parse_floats(const std::string& option, const std::string& text,
                                std::size_t min_count, std::size_t max_count) {
  std::vector<float> values;
  std::size_t start = 0;
  while (true) {
    const auto comma = text.find(',', start);
    const std::string item = text.substr(start, comma - start);
    float v = 0;
    if (!parse_float(item, v)) {
      throw UserError(option + " '" + text + "': '" + item + "' is not a number");
    }
    values.push_back(v);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (values.size() < min_count || values.size() > max_count) {
    const std::string expected = min_count == max_count
                                     ? std::to_string(min_count)
                                     : std::to_string(min_count) + " to " +
                                           std::to_string(max_count);
    throw UserError(option + " '" + text + "': expected " + expected + " comma-separated numbers");
  }
  return values;
}

}  // namespace proctex::cli
