#pragma once
// Errors a user can cause (a bad option, file or value). The CLI prints what() as one line and
// exits with status 2. Internal invariant failures are assertions, not UserErrors.
#include <stdexcept>
#include <string>
#include <utility>
#include <string>

namespace proctex {

class UserError : public std::runtime_error {
 public:
  explicit UserError(const std::string& message) : std::runtime_error(message) {}
};

// A bad value of a setting that a command-line option, a job file's key or a scene's key can
// give. The message reads as the command line spells it, "--dt -1: the time step must be a
// positive number" (`option` "dt", `value` "-1", `rest` ": the time step ..."); a front end that
// took the value from a file rewrites it to name the file's key and position instead
// (`job.toml:3:1: dt = -1: the time step ...`), so that library code never speaks of a flag the
// user did not use.
class SettingError : public UserError {
 public:
  SettingError(std::string option, std::string value, std::string rest)
      : UserError("--" + option + (value.empty() ? "" : " " + value) + rest),
        option_(std::move(option)), value_(std::move(value)), rest_(std::move(rest)) {}
  const std::string& option() const { return option_; }  // the long option's name, without "--"
  const std::string& value() const { return value_; }    // as given; "NAME=VALUE" for --param
  const std::string& rest() const { return rest_; }      // what follows the value

 private:
  std::string option_, value_, rest_;
};

}  // namespace proctex
