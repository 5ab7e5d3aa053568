#pragma once
// What the executors read and write: shading inputs and outputs for a batch of points, in
// structure-of-arrays form (one array per component, one element per lane). Public API: the
// batch type of texture::Evaluator, for programs that lay out their own points (docs/library.md).
#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <string_view>
#include <vector>

namespace proctex::vm {

// The batched executor's register width: it runs a program over chunks of this many lanes.
// A multiple of 4, so that chunks never split a 2x2 quad.
inline constexpr std::size_t kBatchLanes = 256;
static_assert(kBatchLanes % 4 == 0);

// A surface field: a texture's float input that is not a built-in one (`in float b;`), which
// the caller supplies by name, e.g. the renderer's lookup of a reaction-diffusion chemical
// stored at a mesh's cells. values[i] is the field on lane i of the batch.
struct FieldInput {
  std::string_view name;
  const float* values = nullptr;
};

// Per-lane shading inputs. A null array stands for its default on every lane:
// P = 0, N = (0, 0, 1), uv = 0, Pref = P, I = (0, 0, -1), C = 0, Cd = (1, 1, 1, 1),
// frag_coord = 0.
struct ShadingBatch {
  std::size_t count = 0;  // lanes; any number (the batched executor splits it into chunks)
  // Lanes 4q .. 4q+3 form a 2x2 pixel quad: (x, y), (x+1, y), (x, y+1), (x+1, y+1), y up, so
  // dFdx/dFdy are fine derivatives. Requires count % 4 == 0. Without quads derivatives are 0.
  bool quads = false;
  const float* P[3] = {};
  const float* N[3] = {};
  const float* uv[2] = {};
  const float* Pref[3] = {};
  const float* I[3] = {};
  // Concentrations of up to four chemicals (reaction-diffusion reaction terms written in PTL).
  const float* C[4] = {};
  // The surface's colour (RGBA) where the renderer has one: a mesh's vertex colours.
  const float* Cd[4] = {};
  // gl_FragCoord.xy: the sample's window coordinates in pixels, origin at the bottom left of the
  // image, pixel centres at +0.5 (bake: pixel (i, j) is (i + 0.5, H - j - 0.5)); default 0.
  const float* frag_coord[2] = {};
  float time = 0.0f;  // the uniform input `time`
  // The uniform input `tile`: the P-space size of one period for tileable bakes; 0 when the
  // output need not tile.
  float tile[2] = {0.0f, 0.0f};
  // Surface fields, matched by name to the program's (ir::Program::fields) at each run: a few
  // string compares per batch, not per lane. A field the program declares that is not here, or
  // whose values are null, reads 0 on every lane; fields the program does not declare are
  // ignored, so one list can serve several textures. A name given twice is
  // std::invalid_argument. Pointers and names must stay valid during the run.
  std::span<const FieldInput> fields;
};

// An output other than colour, normal and opacity, asked for by name. planes[c] receives
// component c (a null plane is skipped); int outputs arrive converted to float, bools as 0 or 1.
struct NamedOutput {
  std::string_view name;
  std::vector<float*> planes;
};

// Per-lane outputs for lanes [0, count); any null plane is not written.
//   color:   RGBA; a vec3 colour gets alpha 1; without a colour output (0, 0, 0, 1).
//   normal:  the program's Normal output, or the input N when it has none.
//   opacity: the program's Opacity output, or 1.
// Discarded lanes (the program's discard register true) get colour (0, 0, 0, 0) and opacity 0.
// Asking for a named output the program lacks is a UserError.
struct OutputBatch {
  float* color[4] = {};
  float* normal[3] = {};
  float* opacity = nullptr;
  std::vector<NamedOutput> other;
};

struct ExecOptions {
  // A loop whose counter passes this many iterations stops the evaluation with a UserError.
  std::uint64_t max_iterations = 1'000'000;
  // An execution trace, for debugging programs: the ScalarExecutor (only) calls it after every
  // instruction it executes, with the instruction's pc and the bits its destinations now hold
  // on the point's (or quad's) first lane (noise: at most 5).
  std::function<void(std::size_t pc, std::span<const std::uint32_t> dst)> trace;
};

}  // namespace proctex::vm
