#pragma once
// Parsing helpers shared by subcommands: values like "512x256" and "1,0.3,0.2", with errors
// that name the option and the bad value.
#include <string>
#include <vector>

namespace proctex::cli {

struct Size {
  int width;
  int height;
};

// "WxH" with 1 <= W, H <= 16384.
Size parse_size(const std::string& option, const std::string& text);

// Comma-separated floats; exactly `min_count` to `max_count` of them.
std::vector<float> parse_floats(const std::string& option, const std::string& text,
                                std::size_t min_count, std::size_t max_count);

}  // namespace proctex::cli
