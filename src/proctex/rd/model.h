#pragma once
// A reaction-diffusion model: its chemicals, parameters, diffusion rates, starting state and
// reaction term. The solver (solver.h) owns the numerics; a model says only what is specific to
// it. Models are made by name (models.h).
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "proctex/image/image.h"
#include "proctex/rd/domain.h"
#include "proctex/rd/grid.h"
#include "proctex/rd/react_row.h"

namespace proctex::rd {

struct Param {
  std::string name;
  float value = 0.0f;
  std::string help;
};

// Computes rows of the reaction; one per thread, so it may keep scratch space.
class RowReaction {
 public:
  virtual ~RowReaction() = default;
  virtual void react(const ReactRow& row) = 0;
  // True when react() can work out the plain 5-point diffusion term itself (ReactRow::fused).
  virtual bool fuses_diffusion() const { return false; }
};

class Model {
 public:
  virtual ~Model() = default;

  virtual std::string name() const = 0;
  const std::vector<std::string>& species() const { return species_; }
  const std::vector<Param>& params() const { return params_; }
  // Sets a parameter; UserError naming the model and listing its parameters for an unknown name.
  virtual void set(const std::string& name, float value);
  float get(const std::string& name) const;

  // The coefficient of lap(C) for each species, in the units of h (the `h` parameter).
  virtual std::vector<float> diffusion() const = 0;
  // Grid spacing.
  float spacing() const { return get("h"); }
  virtual float default_dt() const { return 1.0f; }
  // Steps the pattern needs to settle at the default dt on this domain.
  virtual int default_steps(const Domain& domain) const = 0;
  // The species shown by a colour map unless --species names another.
  virtual std::string display_species() const = 0;

  // The start on a domain: a Grid of its width x height (cells x 1 on a surface).
  virtual Grid initial_state(const Domain& domain, const InitialState& init,
                             std::uint64_t seed) const = 0;
  // The start on a width x height grid.
  Grid initial_state(int width, int height, const InitialState& init, std::uint64_t seed) const {
    return initial_state(Domain::grid(width, height), init, seed);
  }
  // Per-cell constants of the reaction (Turk's random beta), up to two planes of the domain's
  // cells.
  virtual std::vector<std::vector<float>> cell_data(const Domain& domain, std::uint64_t seed) const;
  // A reaction for rows (spans of cells) of this domain; ReactRow::first says where a row starts.
  virtual std::unique_ptr<RowReaction> reaction(const Domain& domain) const = 0;

 protected:
  Model(std::vector<std::string> species, std::vector<Param> params);
  void set_species(std::vector<std::string> species) { species_ = std::move(species); }

 private:
  std::vector<std::string> species_;
  std::vector<Param> params_;
};

}  // namespace proctex::rd
