#include "proctex/vm/detail/shading_io.h"

#include <stdexcept>
#include <string>

#include "proctex/base/error.h"

namespace proctex::vm::detail {

std::vector<const ir::Output*> named_outputs(const Executable& executable, const OutputBatch& out) {
  std::vector<const ir::Output*> named;
  for (const NamedOutput& request : out.other) {
    const ir::Output* output = executable.find_output(request.name);
    if (!output) {
      std::string known;
      for (const ir::Output& o : executable.program().outputs)
        known += (known.empty() ? "" : ", ") + o.name;
      throw UserError("the texture has no output '" + std::string(request.name) + "'" +
                      (known.empty() ? std::string() : "; outputs: " + known));
    }
    named.push_back(output);
  }
  return named;
}

void check_parameters(const Executable& executable, const ParameterValues& parameters) {
  if (&parameters.executable().decoded() != &executable.decoded()) {
    throw std::invalid_argument("ParameterValues made for another Executable");
  }
  parameters.check_textures_bound();
}

void resolve_fields(const Decoded& d, const ShadingBatch& batch, std::vector<const float*>& field_arrays) {
  field_arrays.assign(d.fields.size(), nullptr);
  for (std::size_t k = 0; k < d.fields.size(); ++k)
    for (const FieldInput& field : batch.fields)
      if (field.name == d.fields[k].name) {
        field_arrays[k] = field.values;
        break;
      }
}

void check_batch(const ShadingBatch& batch) {
  if (batch.quads && batch.count % 4 != 0) {
    throw std::invalid_argument("ShadingBatch: quads need a count divisible by 4, got " +
                                std::to_string(batch.count));
  }
  for (std::size_t i = 0; i < batch.fields.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (batch.fields[i].name == batch.fields[j].name)
        throw std::invalid_argument("ShadingBatch: field '" + std::string(batch.fields[i].name) +
                                    "' is given twice");
}

}  // namespace proctex::vm::detail
