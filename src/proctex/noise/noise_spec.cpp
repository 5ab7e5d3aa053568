#include "proctex/noise/noise_spec.h"

#include <cmath>
#include <utility>

namespace proctex::noise {
namespace {

template <class E, std::size_t N>
std::optional<E> lookup(const std::pair<std::string_view, E> (&table)[N], std::string_view name) {
  for (const auto& [n, e] : table) {
    if (n == name) return e;
  }
  return std::nullopt;
}

template <class E, std::size_t N>
std::string_view reverse_lookup(const std::pair<std::string_view, E> (&table)[N], E e) {
  for (const auto& [n, v] : table) {
    if (v == e) return n;
  }
  return "?";
}

constexpr std::pair<std::string_view, Basis> kBases[] = {
    {"white", Basis::White},       {"value", Basis::Value},
    {"value-linear", Basis::ValueLinear}, {"gradient", Basis::Gradient},
    {"value-gradient", Basis::ValueGradient}, {"simplex", Basis::Simplex},
    {"cellular", Basis::Cellular}};
constexpr std::pair<std::string_view, Fractal> kFractals[] = {{"none", Fractal::None},
                                                               {"fbm", Fractal::Fbm},
                                                               {"turbulence", Fractal::Turbulence},
                                                               {"ridged", Fractal::Ridged},
                                                               {"hybrid", Fractal::Hybrid}};
constexpr std::pair<std::string_view, CellReturn> kCellReturns[] = {
    {"f1", CellReturn::F1}, {"f2", CellReturn::F2}, {"f2-f1", CellReturn::F2MinusF1},
    {"id", CellReturn::CellId}};
constexpr std::pair<std::string_view, Metric> kMetrics[] = {{"euclidean", Metric::Euclidean},
                                                             {"manhattan", Metric::Manhattan},
                                                             {"chebyshev", Metric::Chebyshev}};

}  // namespace

float FractalSpec::gain_for_roughness(float beta, float lacunarity) {
  return std::pow(lacunarity, -beta);
}

std::string_view basis_name(Basis basis) { return reverse_lookup(kBases, basis); }
std::optional<Basis> parse_basis(std::string_view name) { return lookup(kBases, name); }
std::string_view fractal_name(Fractal fractal) { return reverse_lookup(kFractals, fractal); }
std::optional<Fractal> parse_fractal(std::string_view name) { return lookup(kFractals, name); }
std::optional<CellReturn> parse_cell_return(std::string_view name) {
  return lookup(kCellReturns, name);
}
std::optional<Metric> parse_metric(std::string_view name) { return lookup(kMetrics, name); }

}  // namespace proctex::noise
