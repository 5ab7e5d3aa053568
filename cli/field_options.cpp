#include "cli/field_options.h"

#include <filesystem>

#include "proctex/base/error.h"

namespace proctex::cli {

surface::FieldRequest parse_field(const std::string& text) {
  surface::FieldRequest field;
  std::string rest = text;
  const auto equals = rest.find('=');
  if (equals != std::string::npos) {
    field.input = rest.substr(0, equals);
    rest = rest.substr(equals + 1);
  }
  const auto colon = rest.rfind(':');
  if (colon == std::string::npos || colon + 1 == rest.size() || colon == 0)
    throw UserError("--field " + text + ": expected CELLS.ply:PROPERTY (e.g. spots.ply:b), INPUT=CELLS.ply:PROPERTY, or for a vector field "
                    "INPUT=CELLS.ply:a,b,c or CELLS.ply:color");
  field.path = rest.substr(0, colon);
  field.property = rest.substr(colon + 1);
  if (field.input.empty()) field.input = field.property;
  if (!std::filesystem::is_regular_file(field.path))
    throw UserError("--field " + text + ": file not found: '" + field.path + "'");
  return field;
}

}  // namespace proctex::cli
