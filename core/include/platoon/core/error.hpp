#pragma once
// Errors a user can act on. InputError means "your scenario or command line is wrong" and
// becomes exit code 2 in the CLI; anything else is an internal failure (exit code 1).
#include <stdexcept>
#include <string>

namespace platoon::core {

class InputError : public std::runtime_error {
 public:
  InputError(std::string field, const std::string& message)
      : std::runtime_error(field.empty() ? message : field + ": " + message),
        field_(std::move(field)) {}
  const std::string& field() const noexcept { return field_; }

 private:
  std::string field_;
};

}  // namespace platoon::core
