cmake_minimum_required(VERSION 3.25)
project(platoon VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Self-triggered NN-adaptive observer-based platoon control: simulation and verification")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Tests and benchmarks default on only when this is the top-level project (fmt/CLI11 habit).
string(COMPARE EQUAL "${CMAKE_SOURCE_DIR}" "${PROJECT_SOURCE_DIR}" PLATOON_TOP_LEVEL)
option(PLATOON_BUILD_TESTS "Build the tests" ${PLATOON_TOP_LEVEL})
option(PLATOON_BUILD_BENCH "Build the benchmarks" ${PLATOON_TOP_LEVEL})
option(PLATOON_WERROR "Treat warnings as errors (CI)" OFF)
# e.g. "address,undefined" (the `asan` preset): every target, the tests and the package-consumer
# test are built with these sanitizers; UBSan findings are errors, not warnings.
set(PLATOON_SANITIZE "" CACHE STRING "Sanitizers to build with (-fsanitize=...), e.g. address,undefined")
if(PLATOON_SANITIZE)
  add_compile_options(-fsanitize=${PLATOON_SANITIZE} -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=${PLATOON_SANITIZE})
endif()

# libFuzzer targets (fuzz/, the `fuzz` preset): clang only; every library is built with the
# fuzzer's coverage instrumentation.
option(PLATOON_FUZZ "Build the libFuzzer targets (clang)" OFF)
if(PLATOON_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "PLATOON_FUZZ needs clang (libFuzzer), e.g. the `fuzz` preset (clang++-14)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

include(GNUInstallDirs)
include(cmake/PlatoonHelpers.cmake)

# Every dependency comes from the system (scripts/install-deps.sh); nothing is fetched.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED COMPONENTS graph)
find_package(SUNDIALS 6 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(NLopt 2.7 REQUIRED)
# Arb (Debian's libflint-arb-dev) has no CMake package: its header and libraries by name.
find_path(ARB_INCLUDE_DIR arb.h PATH_SUFFIXES flint REQUIRED)
find_library(ARB_LIBRARY NAMES flint-arb arb REQUIRED)
find_library(FLINT_LIBRARY NAMES flint REQUIRED)

add_subdirectory(core)
add_subdirectory(rt_executor)
add_subdirectory(proofs_numeric)
add_subdirectory(io)
add_subdirectory(sweep)
add_subdirectory(cli)
add_subdirectory(python)
if(PLATOON_BUILD_TESTS OR PLATOON_FUZZ)
  add_subdirectory(fuzz)
endif()

if(PLATOON_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  find_package(rapidcheck REQUIRED)
  add_subdirectory(examples)
  add_subdirectory(tests)
endif()
if(PLATOON_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

# Installable package: find_package(platoon) gives platoon::core, ::rt_executor,
# ::proofs_numeric, ::io, ::sweep and platoon_add_cli(name your_files.cpp...), which builds the
# `platoon` command with a user's own plug-ins linked in (tests/consumer does, out of tree).
include(CMakePackageConfigHelpers)
install(TARGETS platoon_core platoon_rt_executor platoon_proofs_numeric platoon_io platoon_sweep
        EXPORT platoonTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY core/include/ rt_executor/include/ proofs_numeric/include/ io/include/
                  sweep/include/
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
set(PLATOON_CLI_INSTALL_DIR ${CMAKE_INSTALL_DATADIR}/platoon/cli)
install(FILES cli/main.cpp cli/commands.cpp cli/verify.cpp cli/sweep.cpp cli/falsify.cpp cli/faults.cpp cli/certify.cpp cli/commands.hpp
              cli/run_support.hpp cli/validators.hpp
        DESTINATION ${PLATOON_CLI_INSTALL_DIR})
install(FILES cmake/platoonCli.cmake DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/platoon)
install(TARGETS platoon RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(TARGET platoon-mpi)
  install(TARGETS platoon-mpi RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
install(EXPORT platoonTargets NAMESPACE platoon:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/platoon)
configure_package_config_file(cmake/platoonConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/platoonConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/platoon
  PATH_VARS PLATOON_CLI_INSTALL_DIR)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/platoonConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/platoonConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/platoonConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/platoon)
