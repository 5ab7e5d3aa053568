#pragma once
// `proctex rd JOB.toml`: a run described in a file, in particular a cascade (Turk 1991's
// cheetah and leopard spots: stages, each starting from the last one's chemicals with new
// parameters, optionally freezing the cells where a chemical has passed a threshold).
//
//   model = "turing"              # the options of `proctex rd`, by their long names
//   mesh = "bunny.ply"            # or size = "256x256"
//   cells = 20000
//   output = "cheetah.ply"
//   [params]                      # --param NAME=VALUE
//   s = 0.05
//   [[stages]]
//   steps = 4000
//   [[stages]]
//   steps = 16000
//   params = { s = 0.0125 }
//   freeze = { species = "b", below = 3.0 }   # or above = ...
//
// Relative file names are relative to the job file's folder.
#include <string>

#include "cli/rd_options.h"
#include "proctex/base/error.h"

namespace proctex::cli {

// UserError "FILE:LINE:COL: KEY: what" for a key that is unknown, of the wrong type or out of
// range, and for a file that is not TOML.
RdArgs read_rd_job(const std::string& path);

// The error in the job file's terms, when `job` came from one and gave the value the error is
// about: "--dt -1: the time step ..." becomes "job.toml:3:1: dt = -1: the time step ...".
// Otherwise the error as it is.
UserError in_job_terms(const SettingError& error, const RdArgs& job);

}  // namespace proctex::cli
