#pragma once
// Showing what a texture computes inside (`proctex bake TEX --show NAME[@LINE]`): the source is
// rewritten so that the value of an expression (a local variable, or any expression in scope)
// is captured where asked, when main returns or at the end of a line, and comes out as named
// outputs the bake reads (texture::bake_outputs). Nothing adds a line, so errors in the
// expression point at the line it was asked for; only the first line of code (where helper
// functions are put) has its columns moved.
#include <array>
#include <optional>
#include <string>

namespace proctex::texture {

// The named outputs of a probed texture: the value's four components (0 past its size) and how
// many it has (1 to 4; 0 where execution did not reach the capture).
inline constexpr std::array<const char*, 5> kProbeOutputs = {"ptl_probe0", "ptl_probe1", "ptl_probe2", "ptl_probe3",
                                                            "ptl_probe_n"};

struct ProbeRequest {
  std::string expression;   // "n", "fbm(P * 4.0)", ...
  std::optional<int> line;  // capture at the end of this line (1-based), else when main returns
};

// "EXPR" or "EXPR@LINE". UserError naming --show for an empty expression or a bad line.
ProbeRequest parse_probe(const std::string& text);

// `source` rewritten to capture the request's value (of type float, vec2-4, int, ivec2-4 or
// bool). A Shadertoy shader's mainImage is wrapped as its main is. UserError when the source has
// no `void main()` or `mainImage` body to wrap, or the line is past its end.
std::string probe_source(const std::string& source, const ProbeRequest& request);

// For a preview on the GPU, where outputs other than the colour do not reach the screen: the
// rewritten source writes the value into the texture's colour output instead (`colour_output`,
// of `colour_components` 3 or 4): a scalar as grey, a vector as RGB, alpha 1.
std::string probe_colour_source(const std::string& source, const ProbeRequest& request, const std::string& colour_output,
                                int colour_components);

// The same with the colour's RGB any vec3 expression of `ptl_probe_value` (vec4) and
// `ptl_probe_count` (float), e.g. "vec3(ptl_probe_value.w, ptl_probe_count, 0.0)": for bakes
// that carry only colours (atlases), in two passes.
std::string probe_rgb_source(const std::string& source, const ProbeRequest& request, const std::string& colour_output,
                             int colour_components, const std::string& rgb);

}  // namespace proctex::texture
