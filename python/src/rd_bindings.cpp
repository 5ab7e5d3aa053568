// proctex.rd.run in C++: a reaction-diffusion run on a grid or on a mesh's surface, as
// `proctex rd` does it (cli/rd_command.cpp, cli/rd_surface.cpp) without the pictures: the result
// is the chemicals, one float32 array each, with the GIL released while the solver runs.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bindings.h"
#include "errors.h"
#include "proctex/base/error.h"
#include "proctex/image/image_io.h"
#include "proctex/mesh/mesh_io.h"
#include "proctex/rd/cell_solver.h"
#include "proctex/rd/models.h"
#include "proctex/rd/ptl_model.h"
#include "proctex/rd/solver.h"
#include "proctex/surface/laplacian.h"
#include "proctex/surface/pipeline.h"
#include "proctex/surface/surface_mesh.h"

namespace py = pybind11;

namespace proctex::python {

namespace {

struct RdRequest {
  std::string model = "turing";
  py::object size;
  std::optional<int> steps;
  std::vector<std::pair<std::string, float>> params;
  std::string preset;
  std::optional<float> dt;
  std::uint64_t seed = 1;
  std::string boundary = "periodic";
  std::string init = "random";
  std::string reaction;  // the general model's: a .ptl/.ir path, PTL source, or an expression for R
  std::string mesh;
  std::size_t cells = 10000;
  int relax = -1;
  std::string laplacian = "turk";
  int threads = 0;
  bool strict = false;
};

// The general model's reaction term, compiled; CompileError with its diagnostics.
std::shared_ptr<const texture::Texture> reaction_texture(const std::string& reaction) {
  if (reaction.empty()) return nullptr;
  const bool path = reaction.ends_with(".ptl") || reaction.ends_with(".ir");
  const bool program = reaction.find("void main") != std::string::npos;
  texture::CompileResult result = path      ? texture::Texture::load(reaction)
                                  : program ? texture::Texture::compile(reaction, "reaction")
                                            : texture::Texture::compile(rd::reaction_program(reaction), "reaction");
  if (!result.texture) raise_compile_error(result);
  return result.texture;
}

// The chemicals of `grid` as arrays of `shape`, each owning its plane (moved, not copied).
py::list planes_as_arrays(rd::Grid& grid, const std::vector<py::ssize_t>& shape) {
  py::list out;
  for (std::vector<float>& plane : grid.planes) {
    auto* owned = new std::vector<float>(std::move(plane));
    py::capsule owner(owned, [](void* p) { delete static_cast<std::vector<float>*>(p); });
    out.append(py::array_t<float>(shape, owned->data(), owner));
  }
  return out;
}

void check_options(const RdRequest& r) {
  if (r.steps && *r.steps < 0) throw UserError("steps " + std::to_string(*r.steps) + ": must not be negative");
  if (r.threads < 0) throw UserError("threads must be 0 (all) or more");
  if (!r.reaction.empty() && r.model != "general") throw UserError("reaction= is the general model's reaction term");
}

rd::SolverOptions solver_options(const RdRequest& r, const rd::Model& model) {
  rd::SolverOptions options;
  options.dt = r.dt.value_or(model.default_dt());
  const auto boundary = rd::parse_boundary(r.boundary);
  if (!boundary) throw UserError("boundary '" + r.boundary + "': expected periodic or zero-flux");
  options.boundary = *boundary;
  options.strict = r.strict;
  options.threads = r.threads;
  options.seed = r.seed;
  return options;
}

// Returns (species names, chemical arrays, cell positions or None, cell normals or None).
py::tuple run(const RdRequest& r) {
  check_options(r);
  std::unique_ptr<rd::Model> model = rd::make_model(r.model, reaction_texture(r.reaction));
  if (!r.preset.empty()) rd::apply_preset(*model, r.preset);
  for (const auto& [name, value] : r.params) model->set(name, value);
  rd::SolverOptions options = solver_options(r, *model);
  rd::InitialState init;
  image::Image init_image;
  if (r.init == "spot") {
    init.kind = rd::InitialState::Kind::Spot;
  } else if (r.init != "random") {
    if (!r.mesh.empty())
      throw UserError("init '" + r.init + "': a start from an image needs a grid; on a mesh use random or spot");
    init_image = image::read_image(r.init);
    init.kind = rd::InitialState::Kind::Image;
    init.image = &init_image;
  }

  if (r.mesh.empty()) {
    const Size2 size = image_size(r.size, "size");
    const rd::Domain domain = rd::Domain::grid(size.width, size.height);
    options.steps = r.steps.value_or(model->default_steps(domain));
    rd::Grid grid = model->initial_state(size.width, size.height, init, r.seed);
    {
      py::gil_scoped_release release;
      rd::simulate(*model, grid, options);
    }
    return py::make_tuple(model->species(), planes_as_arrays(grid, {size.height, size.width}), py::none(),
                          py::none());
  }

  if (r.cells < 4 || r.cells > (std::size_t{1} << 27))
    throw UserError("cells " + std::to_string(r.cells) + ": give 4 to 134217728 cells");
  const surface::LaplacianKind laplacian = surface::parse_laplacian(r.laplacian);
  std::unique_ptr<surface::Pipeline> pipeline;
  rd::Grid state;
  {
    py::gil_scoped_release release;
    const surface::SurfaceMesh mesh = surface::prepare_surface(mesh::load_mesh(r.mesh), r.mesh);
    surface::PipelineOptions pipeline_options;
    pipeline_options.cells = r.cells;
    pipeline_options.seed = r.seed;
    pipeline_options.relax_iterations = r.relax;
    pipeline_options.threads = r.threads;
    pipeline = std::make_unique<surface::Pipeline>(surface::build_pipeline(mesh, pipeline_options));
    const surface::CellGraph& cells = pipeline->cells;
    const rd::Domain domain = rd::Domain::cells(cells);
    rd::SurfaceDiffusion diffusion;
    diffusion.weights = surface::laplacian_weights(cells, laplacian, model->spacing());
    options.steps = r.steps.value_or(model->default_steps(domain));
    rd::CellSimulation simulation(*model, cells, diffusion, model->initial_state(domain, init, r.seed), options);
    simulation.advance(options.steps);
    state = simulation.state();
  }
  const surface::CellGraph& cells = pipeline->cells;
  const auto count = static_cast<py::ssize_t>(cells.size());
  py::array_t<float> positions({count, py::ssize_t{3}}), normals({count, py::ssize_t{3}});
  for (std::size_t i = 0; i < cells.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      positions.mutable_data()[3 * i + c] = cells.sites[i].position[c];
      normals.mutable_data()[3 * i + c] = cells.normals[i][c];
    }
  return py::make_tuple(model->species(), planes_as_arrays(state, {count}), positions, normals);
}

}  // namespace

void register_rd(py::module_& m) {
  m.def("run",
        [](const std::string& model, const py::object& size, std::optional<int> steps, const py::dict& params,
           const std::string& preset, std::optional<float> dt, std::uint64_t seed, const std::string& boundary,
           const std::string& init, const std::string& reaction, const std::string& mesh, std::size_t cells,
           int relax, const std::string& laplacian, int threads, bool strict) {
          RdRequest r{model, size, steps, {}, preset, dt, seed, boundary, init, reaction, mesh, cells, relax,
                      laplacian, threads, strict};
          for (const auto& [key, value] : params) {
            const std::string name = py::str(key);
            try {
              r.params.emplace_back(name, value.cast<float>());
            } catch (const py::cast_error&) {
              throw UserError("params['" + name + "']: " + std::string(py::str(py::repr(value))) + " is not a number");
            }
          }
          return run(r);
        },
        py::arg("model"), py::arg("size"), py::arg("steps"), py::arg("params"), py::arg("preset"), py::arg("dt"),
        py::arg("seed"), py::arg("boundary"), py::arg("init"), py::arg("reaction"), py::arg("mesh"),
        py::arg("cells"), py::arg("relax"), py::arg("laplacian"), py::arg("threads"), py::arg("strict"));
  m.def("models", [] { return rd::model_names(); });
}

}  // namespace proctex::python
