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
  // An error about `field` whose message is `message` as it is (not prefixed): a validation
  // that lists several problems keeps its first field for programmatic use (Python's .field).
  static InputError verbatim(std::string field, const std::string& message) {
    InputError e("", message);
    e.field_ = std::move(field);
    return e;
  }
  const std::string& field() const noexcept { return field_; }

 private:
  std::string field_;
};

}  // namespace platoon::core
