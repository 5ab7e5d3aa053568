#pragma once
// PTL's types: scalars, vectors, matrices (column-major, cols x rows), structs and fixed-size
// one-dimensional arrays of any of them. A value of any type is scalarised into components().
#include <cstdint>
#include <string>
#include <vector>

#include "proctex/base/source_loc.h"
#include "proctex/ir/program.h"

namespace proctex::lang::detail {

// Sampler2D: an image texture (`uniform sampler2D tex;`), which only texture functions take.
enum class Base : std::uint8_t { Error, Void, Bool, Int, Float, Struct, Sampler2D };

struct StructInfo;

struct Type {
  Base base = Base::Error;
  std::uint8_t cols = 1;  // matrices: columns; otherwise 1
  std::uint8_t rows = 1;  // vectors: size; matrices: rows
  int array = 0;          // 0: not an array; otherwise its size
  const StructInfo* def = nullptr;

  static Type scalar(Base base) { return Type{base, 1, 1, 0, nullptr}; }
  static Type vector(Base base, int size) {
    return Type{base, 1, static_cast<std::uint8_t>(size), 0, nullptr};
  }
  static Type matrix(int cols, int rows) {
    return Type{Base::Float, static_cast<std::uint8_t>(cols), static_cast<std::uint8_t>(rows), 0,
                nullptr};
  }
  static Type error() { return Type{}; }
  static Type void_type() { return scalar(Base::Void); }

  bool is_error() const { return base == Base::Error; }
  bool is_void() const { return base == Base::Void && array == 0; }
  bool is_array() const { return array > 0; }
  bool is_struct() const { return base == Base::Struct && array == 0; }
  bool is_basic() const {  // scalar, vector or matrix
    return array == 0 && (base == Base::Bool || base == Base::Int || base == Base::Float);
  }
  bool is_scalar() const { return is_basic() && cols == 1 && rows == 1; }
  bool is_vector() const { return is_basic() && cols == 1 && rows > 1; }
  bool is_matrix() const { return is_basic() && cols > 1; }
  bool is_numeric() const { return is_basic() && base != Base::Bool; }
  int size() const { return cols * rows; }  // components of a basic type
  Type element() const;                      // array element, matrix column, vector component
  Type with_base(Base b) const {
    Type t = *this;
    t.base = b;
    return t;
  }
  bool operator==(const Type& other) const {
    return base == other.base && cols == other.cols && rows == other.rows &&
           array == other.array && def == other.def;
  }
  // Scalar components when scalarised.
  int components() const;
  std::string name() const;
  // Does the type contain an array or a struct (no operators apart from = == !=).
};

struct Field {
  std::string name;
  Type type;
  int offset = 0;  // first component
};

struct StructInfo {
  std::string name;
  std::vector<Field> fields;
  int components = 0;
  SourceLoc loc;
};

// The IR register type of each scalar component of `type`, in order.
void component_types(const Type& type, std::vector<ir::Type>& out);
ir::Type ir_type(Base base);

// More components than this in one value is an error (it would scalarise into too many registers).
inline constexpr int kMaxComponents = 4096;

}  // namespace proctex::lang::detail
