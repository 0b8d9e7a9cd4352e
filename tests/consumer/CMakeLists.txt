# A downstream project: find the installed platoon package and link platoon::core.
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
