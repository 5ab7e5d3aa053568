#pragma once
// Points files for --points: one point per line, coordinates separated by spaces, tabs or
// commas; blank lines and '#' comments are skipped.
#include <istream>
#include <string>
#include <vector>

namespace proctex::cli {

// The points of `in`, `dims` floats each, flattened. Throws UserError naming `name` and the line
// for a field that is not a finite number or a line with another number of coordinates.
std::vector<float> read_points(std::istream& in, const std::string& name, int dims,
                               const std::string& dims_hint);

}  // namespace proctex::cli
