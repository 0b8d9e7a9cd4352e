#include <stdexcept>

#include "commands.hpp"

namespace platoon::cli {
int cmd_verify(const VerifyOptions&) {
  throw std::runtime_error("verify: not built yet");
}
}  // namespace platoon::cli
