#pragma once
// The values of a program's parameters (its `uniform` declarations) for one evaluation: the
// bits of every component, initialised from the defaults and set by name. Executors read them
// at the start of every run(), so a value set between runs takes effect on the next one.
#include <cstdint>
#include <initializer_list>
#include <span>
#include <string>
#include <string_view>
#include <memory>
#include <vector>

#include "proctex/vm/executable.h"
#include "proctex/vm/texture_image.h"

namespace proctex::vm {

class ParameterValues {
 public:
  explicit ParameterValues(const Executable& executable);

  // Sets every component of parameter `name` from numbers, converted to each component's type:
  // floats are rounded to float, ints and bools must be whole numbers (bools 0 or 1). Throws
  // UserError for an unknown name, a wrong number of components or a value that does not fit.
  void set(std::string_view name, std::span<const double> values);
  void set(std::string_view name, std::initializer_list<double> values) {
    set(name, std::span<const double>(values.begin(), values.size()));
  }
  // Sets the raw bits of every component.
  void set_bits(std::string_view name, std::span<const std::uint32_t> bits);
  // Back to the program's defaults.
  void reset();

  std::span<const std::uint32_t> bits(std::string_view name) const;

  // Binds the image texture `name` (`uniform sampler2D name;`); UserError, listing the
  // texture's samplers, for a name that is not one.
  void set_texture(std::string_view name, std::shared_ptr<const TextureImage> image);
  // Per slot of program().textures: the bound image, or null.
  const std::vector<std::shared_ptr<const TextureImage>>& textures() const { return textures_; }
  // UserError, naming the sampler and its line, when one has no image.
  void check_textures_bound() const;
  // Per parameter of program().params, in order: the bits of its components.
  const std::vector<std::vector<std::uint32_t>>& all_bits() const { return values_; }
  const Executable& executable() const { return executable_; }

 private:
  std::size_t index_of(std::string_view name) const;

  Executable executable_;  // a copy: shares the decoded program
  std::vector<std::vector<std::uint32_t>> values_;
  std::vector<std::shared_ptr<const TextureImage>> textures_;
};

}  // namespace proctex::vm
