#include "proctex/lang/detail/types.h"

namespace proctex::lang::detail {

Type Type::element() const {
  Type t = *this;
  if (array > 0) {
    t.array = 0;
  } else if (cols > 1) {
    t.cols = 1;
  } else {
    t.rows = 1;
  }
  return t;
}

int Type::components() const {
  int one = 0;
  switch (base) {
    case Base::Error:
    case Base::Void:
    case Base::Sampler2D: one = 0; break;  // bound by name (ir::TextureSlot), held in no register
    case Base::Struct: one = def ? def->components : 0; break;
    default: one = cols * rows; break;
  }
  return array > 0 ? one * array : one;
}

std::string Type::name() const {
  std::string out;
  switch (base) {
    case Base::Error: return "<error>";
    case Base::Void: out = "void"; break;
    case Base::Struct: out = def ? def->name : "struct"; break;
    case Base::Sampler2D: out = "sampler2D"; break;
    case Base::Bool:
    case Base::Int:
    case Base::Float: {
      const char* scalar = base == Base::Bool ? "bool" : base == Base::Int ? "int" : "float";
      const char* prefix = base == Base::Bool ? "bvec" : base == Base::Int ? "ivec" : "vec";
      if (cols > 1) {
        out = "mat" + std::to_string(cols);
        if (rows != cols) out += "x" + std::to_string(rows);
      } else if (rows > 1) {
        out = prefix + std::to_string(rows);
      } else {
        out = scalar;
      }
      break;
    }
  }
  if (array > 0) out += "[" + std::to_string(array) + "]";
  return out;
}

ir::Type ir_type(Base base) {
  switch (base) {
    case Base::Int: return ir::Type::Int;
    case Base::Bool: return ir::Type::Bool;
    default: return ir::Type::Float;
  }
}

void component_types(const Type& type, std::vector<ir::Type>& out) {
  const int count = type.array > 0 ? type.array : 1;
  for (int i = 0; i < count; ++i) {
    if (type.base == Base::Struct) {
      if (!type.def) continue;
      for (const Field& field : type.def->fields) component_types(field.type, out);
    } else if (type.base != Base::Error && type.base != Base::Void) {
      for (int c = 0; c < type.cols * type.rows; ++c) out.push_back(ir_type(type.base));
    }
  }
}

}  // namespace proctex::lang::detail
