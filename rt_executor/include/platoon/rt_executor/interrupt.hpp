#pragma once
// The process-wide request to stop (core/interrupt.hpp), by the names the executor's users
// have always called it.
#include "platoon/core/interrupt.hpp"

namespace platoon::rt {

using core::interrupt_request;
using core::Interrupted;
using core::throw_if_interrupted;

}  // namespace platoon::rt
