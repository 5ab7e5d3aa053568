#include "proctex/surface/pipeline.h"

#include "proctex/base/error.h"

namespace proctex::surface {

Pipeline build_pipeline(const SurfaceMesh& mesh, const PipelineOptions& options) {
  if (options.cells < 4 || options.cells > (std::size_t{1} << 27))
    throw UserError("--cells " + std::to_string(options.cells) + ": give 4 to 134217728 cells");
  Pipeline out;
  std::vector<SurfacePoint> points = random_points(mesh, options.cells, options.seed, options.threads);
  if (options.keep_stages) out.random = points;
  // Relaxing points in space order keeps each pass's neighbours in cache: 1.5 to 5 times faster
  // passes, measured at 25k to 400k points (bench/surface_bench).
  sort_spatially(points);
  RelaxOptions relax_options;
  relax_options.iterations = options.relax_iterations;
  relax_options.threads = options.threads;
  relax_options.on_pass = options.on_pass;
  out.relaxation = relax(mesh, points, relax_options);
  sort_spatially(points);
  CellOptions cell_options;
  cell_options.threads = options.threads;
  cell_options.keep_polygons = options.keep_stages;
  out.cells = build_cells(mesh, std::move(points), cell_options, &out.polygons);
  return out;
}

}  // namespace proctex::surface
