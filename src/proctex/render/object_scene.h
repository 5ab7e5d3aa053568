#pragma once
// The scene `proctex render TEX.ptl --object SHAPE` renders, for showing one texture: the object
// on a ground plane under the default camera and light (camera at (0, 3.2, -4.2), 40 degrees,
// light at (-5, 8, -6): the framing of the renderer's benchmarks).
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "proctex/render/scene.h"

namespace proctex::render {

// `shape`: torus, sphere, plane (a wall at z = 0, where 2D textures drawing in P.xy show), box,
// cylinder, vase, or an existing mesh file (fitted to the unit box). `parameters`: "NAME=VALUE"
// settings of the texture's uniforms. UserError for a shape that is none of these.
Scene object_scene(const std::string& texture, const std::string& shape,
                   const std::vector<std::string>& parameters = {});

// "gaussian", "mitchell", "box"; nothing for any other name.
std::optional<Settings::Filter> parse_filter(std::string_view name);
// "clamp", "reinhard"; nothing for any other name.
std::optional<Settings::ToneMap> parse_tone_map(std::string_view name);

}  // namespace proctex::render
