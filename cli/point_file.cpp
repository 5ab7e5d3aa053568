#include "cli/point_file.h"

#include <cmath>
#include <cstdlib>
#include <sstream>

#include "proctex/base/error.h"

namespace proctex::cli {

std::vector<float> read_points(std::istream& in, const std::string& name, int dims,
                               const std::string& dims_hint) {
  std::vector<float> points;
  std::string line;
  int line_number = 0;
  std::vector<float> p;
  while (std::getline(in, line)) {
    ++line_number;
    for (char& c : line) {
      if (c == ',' || c == '\t' || c == '\r') c = ' ';
    }
    std::istringstream fields(line);
    p.clear();
    std::string field;
    while (fields >> field) {
      if (field[0] == '#') break;
      char* end = nullptr;
      const float v = std::strtof(field.c_str(), &end);
      if (*end != '\0' || !std::isfinite(v)) {
        throw UserError(name + ":" + std::to_string(line_number) + ": '" + field +
                        "' is not a finite number");
      }
      p.push_back(v);
    }
    if (p.empty()) continue;
    if (static_cast<int>(p.size()) != dims) {
      throw UserError(name + ":" + std::to_string(line_number) + ": expected " +
                      std::to_string(dims) + " coordinates" + dims_hint + ", got " +
                      std::to_string(p.size()));
    }
    points.insert(points.end(), p.begin(), p.end());
  }
  return points;
}

}  // namespace proctex::cli
