# A downstream project: find the installed platoon package, link platoon::core, and build the
# user's own `platoon` command with its own controller family with constants, plant with a
# parameter, fault model and claim linked in (platoon_add_cli, docs/extending.md). The family,
# the plant and the fault model are the worked examples' files (PLATOON_EXAMPLES_DIR), compiled
# here as any user's would be.
cmake_minimum_required(VERSION 3.25)
project(platoon_consumer CXX)
find_package(platoon REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE platoon::core)
# The public headers compile cleanly in a user's build (no -Wno-psabi there: a lane vector
# passed or returned by value in a header would make GCC warn in every including file). As
# plain includes, not system ones, which would hide their warnings.
set_target_properties(consumer PROPERTIES NO_SYSTEM_FROM_IMPORTED ON)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(consumer PRIVATE -Wall -Wextra -Wpedantic -Werror)
endif()

# The command is built in the plain build only (PLATOON_CONSUMER_COMMAND=OFF under a
# sanitizer: CI time; the same plug-ins run under the sanitizers in tests/examples).
option(PLATOON_CONSUMER_COMMAND "Build the user's own command (my_platoon)" ON)
if(PLATOON_CONSUMER_COMMAND)
  platoon_add_cli(my_platoon ${PLATOON_EXAMPLES_DIR}/controllers/pd_consensus.cpp
                             ${PLATOON_EXAMPLES_DIR}/plants/linear_drag.cpp
                             ${PLATOON_EXAMPLES_DIR}/faults/actuator_losses.cpp speed_limit_claim.cpp)
endif()
