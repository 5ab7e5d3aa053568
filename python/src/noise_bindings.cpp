// proctex.noise in C++: grids and point lists through the batched kernels, the GIL released
// while they run, results written straight into NumPy arrays.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <string>
#include <vector>

#include "bindings.h"
#include "proctex/base/error.h"
#include "proctex/noise/noise.h"
#include "proctex/noise/sampling.h"

namespace py = pybind11;

namespace proctex::python {

namespace {

using FloatArray = py::array_t<float, py::array::c_style | py::array::forcecast>;

// The Python keywords as a NoiseSpec, checked as the command checks its options.
struct NoiseArgs {
  std::string type = "gradient", fractal = "none";
  float frequency = 8.0f, octaves = 6.0f, lacunarity = noise::kDefaultLacunarity, gain = 0.5f;
  std::uint32_t seed = 0;
  bool tileable = false;
  int threads = 0;
};

noise::NoiseSpec spec_of(const NoiseArgs& a) {
  noise::NoiseSpec spec;
  const auto basis = noise::parse_basis(a.type);
  if (!basis) throw UserError("type '" + a.type + "': not a noise (gradient, value, simplex, cellular, ...)");
  const auto fractal = noise::parse_fractal(a.fractal);
  if (!fractal) throw UserError("fractal '" + a.fractal + "': must be none, fbm, turbulence, ridged or hybrid");
  spec.basis.basis = *basis;
  spec.basis.seed = a.seed;
  spec.fractal.kind = *fractal;
  spec.fractal.octaves = a.octaves;
  spec.fractal.lacunarity = a.lacunarity;
  spec.fractal.gain = a.gain;
  return spec;
}

int threads_of(int threads) {
  if (threads < 0) throw UserError("threads " + std::to_string(threads) + ": must be 0 (all) or more");
  return threads;
}

// An (h, w) or (d, h, w) grid in image order: pixel (i, j) of slice k is the noise at
// x = (i + 0.5) s, y = (h - j - 0.5) s and, in 3D, z = (k + 0.5) s, s = frequency / w, as
// `proctex noise --frequency` samples the image plane. tileable: one period over the grid.
py::array_t<float> grid(const std::vector<py::ssize_t>& shape, const NoiseArgs& a) {
  if (shape.size() != 2 && shape.size() != 3) throw UserError("shape must be (h, w) or (d, h, w)");
  for (py::ssize_t n : shape)
    if (n < 1 || n > 65536) throw UserError("shape: every size must be from 1 to 65536");
  const std::size_t total = static_cast<std::size_t>(shape[0]) * shape[1] * (shape.size() == 3 ? shape[2] : 1);
  if (total > (std::size_t{1} << 30)) throw UserError("shape: at most 2^30 values");
  if (!(a.frequency > 0.0f) || !std::isfinite(a.frequency))
    throw UserError("frequency " + std::to_string(a.frequency) + ": must be a positive number");
  const int dims = static_cast<int>(shape.size());
  const int width = static_cast<int>(shape.back()), height = static_cast<int>(shape[shape.size() - 2]);
  const int depth = dims == 3 ? static_cast<int>(shape[0]) : 1;
  noise::NoiseSpec spec = spec_of(a);
  if (a.tileable) {
    const double across = a.frequency;
    const double periods[3] = {across, across * height / width, across * depth / width};
    for (int k = 0; k < dims; ++k) {
      if (!(periods[k] >= 1.0) || std::floor(periods[k]) != periods[k])
        throw UserError("tileable needs frequency * size / width to be a whole number on every axis");
      spec.basis.period[k] = static_cast<std::int32_t>(periods[k]);
    }
  }
  const noise::Noise n(spec, dims);
  py::array_t<float> out(shape);
  float* data = out.mutable_data();
  const int threads = threads_of(a.threads);
  {
    py::gil_scoped_release release;
    noise::Slice slice;
    slice.width = width;
    slice.height = height;
    slice.step = static_cast<double>(a.frequency) / width;
    for (int k = 0; k < depth; ++k) {
      slice.origin[2] = (k + 0.5) * slice.step;
      noise::sample_slice_into(n, slice, threads, data + static_cast<std::size_t>(k) * width * height);
    }
  }
  return out;
}

// Values (and gradients) at an (N, D) array of points, D = 1..4.
py::object points(const FloatArray& xyz, const NoiseArgs& a, bool gradient) {
  if (xyz.ndim() != 2 || xyz.shape(1) < 1 || xyz.shape(1) > 4)
    throw UserError("points must be an (N, D) array with D from 1 to 4, got shape " + shape_text(xyz));
  const std::size_t count = static_cast<std::size_t>(xyz.shape(0));
  const int dims = static_cast<int>(xyz.shape(1));
  const noise::Noise n(spec_of(a), dims);
  // The kernels read and write structure of arrays: one plane per axis.
  std::vector<float> coords(count * dims);
  const float* p = xyz.data();
  for (std::size_t i = 0; i < count; ++i)
    for (int d = 0; d < dims; ++d) coords[d * count + i] = p[i * dims + d];
  py::array_t<float> values(static_cast<py::ssize_t>(count));
  py::array_t<float> grads({static_cast<py::ssize_t>(dims), static_cast<py::ssize_t>(gradient ? count : 0)});
  const int threads = threads_of(a.threads);
  {
    py::gil_scoped_release release;
    const float* planes[4];
    float* g[4];
    for (int d = 0; d < dims; ++d) {
      planes[d] = coords.data() + d * count;
      g[d] = gradient ? grads.mutable_data() + d * count : nullptr;
    }
    n.evaluate_parallel(count, planes, values.mutable_data(), gradient ? g : nullptr, threads);
  }
  if (!gradient) return values;
  return py::make_tuple(values, grads.attr("T"));  // (N, D), a view of the planes
}

// The keywords of grid (for_grid) or points; points take no frequency or tileable, since the
// caller scales its own points.
NoiseArgs args_from(const py::kwargs& kw, bool for_grid) {
  NoiseArgs a;
  for (const auto& [key, value] : kw) {
    const std::string k = py::str(key);
    if (!for_grid && (k == "frequency" || k == "tileable"))
      throw UserError("points take no '" + k + "': scale the points instead (or use a periodic texture)");
    if (k == "type") a.type = py::str(value);
    else if (k == "fractal") a.fractal = value.is_none() ? "none" : std::string(py::str(value));
    else if (k == "frequency") a.frequency = value.cast<float>();
    else if (k == "octaves") a.octaves = value.cast<float>();
    else if (k == "lacunarity") a.lacunarity = value.cast<float>();
    else if (k == "gain") a.gain = value.cast<float>();
    else if (k == "seed") {
      const long long s = value.cast<long long>();
      if (s < 0 || s > 0xffffffffLL) throw UserError("seed " + std::to_string(s) + ": must be from 0 to 2^32 - 1");
      a.seed = static_cast<std::uint32_t>(s);
    } else if (k == "tileable") a.tileable = value.cast<bool>();
    else if (k == "threads") a.threads = value.cast<int>();
    else throw UserError("unknown keyword '" + k + "'");
  }
  return a;
}

// The `noise` package's pnoise3: octaves of Perlin's improved noise summed with amplitude
// persistence^i at frequency lacunarity^i, divided by the sum of the amplitudes.
py::array_t<float> pnoise(const std::vector<FloatArray>& coords, int octaves, float persistence,
                          float lacunarity, std::uint32_t base) {
  if (octaves < 1 || octaves > 32) throw UserError("octaves " + std::to_string(octaves) + ": must be from 1 to 32");
  const py::ssize_t size = coords[0].size();
  for (const FloatArray& c : coords)
    if (c.size() != size) throw UserError("the coordinates must have the same number of values");
  noise::NoiseSpec spec;
  spec.basis.seed = base;
  const noise::Noise n(spec, static_cast<int>(coords.size()));
  py::array_t<float> out(coords[0].request().shape);
  float* o = out.mutable_data();
  std::vector<const float*> c;
  for (const FloatArray& a : coords) c.push_back(a.data());
  {
    py::gil_scoped_release release;
    const std::size_t dims = c.size();
    for (py::ssize_t i = 0; i < size; ++i) {
      double total = 0.0, max = 0.0, amp = 1.0, freq = 1.0;
      for (int k = 0; k < octaves; ++k) {
        float p[3];
        for (std::size_t d = 0; d < dims; ++d) p[d] = static_cast<float>(c[d][i] * freq);
        total += n.evaluate(p) * amp;
        max += amp;
        freq *= lacunarity;
        amp *= persistence;
      }
      o[i] = static_cast<float>(octaves == 1 ? total : total / max);
    }
  }
  return out;
}

}  // namespace

void register_noise(py::module_& m) {
  m.def("grid", [](const std::vector<py::ssize_t>& shape, const py::kwargs& kw) { return grid(shape, args_from(kw, true)); },
        py::arg("shape"),
        "An (h, w) or (d, h, w) float32 array of noise, image order (row 0 at the top). Keywords: "
        "type, fractal, frequency (cells across the width), octaves, lacunarity, gain, seed, tileable, threads.");
  m.def("points",
        [](const FloatArray& xyz, bool gradient, const py::kwargs& kw) { return points(xyz, args_from(kw, false), gradient); },
        py::arg("xyz"), py::kw_only(), py::arg("gradient") = false,
        "Noise at an (N, D) array of points (D = 1..4): an (N,) array, with gradient=True also the (N, D) gradients. "
        "Keywords as grid, except frequency and tileable (scale the points instead).");
  m.def("pnoise2",
        [](const FloatArray& x, const FloatArray& y, int octaves, float persistence, float lacunarity, std::uint32_t base) {
          return pnoise({x, y}, octaves, persistence, lacunarity, base);
        },
        py::arg("x"), py::arg("y"), py::arg("octaves") = 1, py::arg("persistence") = 0.5f, py::arg("lacunarity") = 2.0f,
        py::arg("base") = 0u, "As the noise package's pnoise2 (base selects a seed); x, y may be arrays.");
  m.def("pnoise3",
        [](const FloatArray& x, const FloatArray& y, const FloatArray& z, int octaves, float persistence,
           float lacunarity, std::uint32_t base) { return pnoise({x, y, z}, octaves, persistence, lacunarity, base); },
        py::arg("x"), py::arg("y"), py::arg("z"), py::arg("octaves") = 1, py::arg("persistence") = 0.5f,
        py::arg("lacunarity") = 2.0f, py::arg("base") = 0u,
        "As the noise package's pnoise3 (Perlin's improved noise; base selects a seed); x, y, z may be arrays.");
}

}  // namespace proctex::python
