#pragma once
// Errors a user can cause (a bad option, file or value). The CLI prints what() as one line and
// exits with status 2. Internal invariant failures are assertions, not UserErrors.
#include <stdexcept>
#include <string>

namespace proctex {

class UserError : public std::runtime_error {
 public:
  explicit UserError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace proctex
