#pragma once
// Evaluating a texture at a list of points (`proctex bake --points`): P = the point, Pref = P,
// uv = (x, y) and N = (0, 0, 1) unless PointOptions gives them, surface fields as
// PointOptions::fields gives them. There are no pixel quads, so derivatives are 0.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "proctex/texture/texture.h"
#include "proctex/vm/parameter_values.h"

namespace proctex::texture {

// A surface field's value at each point: values[i] at points[i].
struct PointField {
  std::string name;
  std::vector<float> values;
};

struct PointOptions {
  int threads = 0;
  float time = 0.0f;
  std::uint64_t max_iterations = 1'000'000;
  bool reference = false;
  // Surface fields by name (Texture::field_inputs()); a field of the texture not listed reads 0,
  // one the texture lacks is ignored. Each needs one value per point (else UserError).
  std::vector<PointField> fields;
  // The normal and the surface parameters per point; empty: the defaults above. When given,
  // one per point (else UserError).
  std::vector<std::array<float, 3>> normals;
  std::vector<std::array<float, 2>> uvs;
};

// RGBA per point (alpha times opacity, as bake()).
std::vector<std::array<float, 4>> evaluate_points(const Texture& texture,
                                                  const vm::ParameterValues& parameters,
                                                  const std::vector<std::array<float, 3>>& points,
                                                  const PointOptions& options = {});

// The texture's float outputs `names` at each point: values[k][i] is output k at point i.
// UserError for a name the texture has no float output of.
std::vector<std::vector<float>> evaluate_point_outputs(const Texture& texture, const vm::ParameterValues& parameters,
                                                       const std::vector<std::array<float, 3>>& points,
                                                       const std::vector<std::string>& names,
                                                       const PointOptions& options = {});

}  // namespace proctex::texture
