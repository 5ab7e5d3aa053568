#pragma once
// Diffusion on cells: the Laplacian of a field C given at the cells, lap_i = sum_j w_ij (C_j -
// C_i), with weights from the cells' shared Voronoi edges (cells.h), in the units of a model
// whose grid spacing is h (so a model's parameters mean the same on a mesh as on its grid at the
// same cell spacing).
//
//   turk  Turk (1991): the edge lengths, normalised to sum to 1 around a cell, are the diffusion
//         coefficients. To keep the pairs symmetric (so diffusion conserves sum C exactly) a
//         pair is normalised by the mean of its two cells' perimeters, which agree to within the
//         cells' variation. Scaled by 2 sqrt(3) / h^2, which makes it the Laplacian on a regular
//         hexagonal arrangement whose cells have area h^2 (a cell's edge weights then are 1/6
//         each and sum_j (C_j - C_i) / 6 = a^2 / 4 lap C, with a^2 = 2 h^2 / sqrt(3)).
//   fv    finite volumes: w_ij = (l_ij / d_ij) / A_i, edge length over distance over the cell's
//         area, lengths measured in units where the mean cell has area h^2. Exact for linear
//         functions on a plane; converges to the Laplace-Beltrami operator; conserves
//         sum A_i C_i. A cell's area counts as at least a fifth of the mean (a cell squeezed
//         against a rim would otherwise force tiny time steps).
#include <string>
#include <vector>

#include "proctex/surface/cells.h"

namespace proctex::surface {

enum class LaplacianKind { Turk, FiniteVolume };

// "turk" or "fv"; UserError naming --laplacian otherwise.
LaplacianKind parse_laplacian(const std::string& name);

// The area fv divides cell i's flux by (its own, or a fifth of the mean cell's if more): sum of
// this times C is what fv diffusion conserves.
double finite_volume_area(const CellGraph& graph, std::size_t i);

// w_ij in the CSR layout of graph.neighbours.
std::vector<float> laplacian_weights(const CellGraph& graph, LaplacianKind kind, float h = 1.0f);

}  // namespace proctex::surface
