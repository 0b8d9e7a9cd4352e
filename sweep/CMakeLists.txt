platoon_add_library(sweep
  SOURCES src/spec.cpp src/case.cpp src/outcome.cpp src/progress.cpp src/summary.cpp src/runner.cpp
          src/resume.cpp src/mpi.cpp src/report.cpp src/report_interactive.cpp src/stream.cpp
          src/falsify_spec.cpp src/falsify_search.cpp src/falsify.cpp
          src/certify_spec.cpp src/certify_report.cpp
  DEPS platoon::io platoon::proofs_numeric yaml-cpp nlohmann_json::nlohmann_json fmt::fmt)
# The falsifier's local searches (src/falsify_search.cpp): NLopt's derivative-free methods.
target_link_libraries(platoon_sweep PRIVATE NLopt::nlopt)
# identity.json records the version that started a sweep (src/resume.cpp).
target_compile_definitions(platoon_sweep PRIVATE PLATOON_VERSION="${PROJECT_VERSION}")

# The interactive report's JavaScript (src/report_js.hpp): embedded from js/node_modules when
# scripts/install-deps.sh has installed it there (npm ci); nothing is downloaded here. Without it
# the report is static (PNG/SVG) and says why.
set(PLATOON_JS_DIR ${PROJECT_SOURCE_DIR}/js/node_modules)
set(platoon_report_js
    "vega=${PLATOON_JS_DIR}/vega/build/vega.min.js=${PLATOON_JS_DIR}/vega/package.json"
    "vega-lite=${PLATOON_JS_DIR}/vega-lite/build/vega-lite.min.js=${PLATOON_JS_DIR}/vega-lite/package.json"
    "vega-embed=${PLATOON_JS_DIR}/vega-embed/build/vega-embed.min.js=${PLATOON_JS_DIR}/vega-embed/package.json")
set(platoon_report_js_files "")
foreach(spec IN LISTS platoon_report_js)
  string(REPLACE "=" ";" parts "${spec}")
  list(GET parts 1 js)
  list(GET parts 2 package)
  list(APPEND platoon_report_js_files ${js} ${package})
endforeach()
find_package(Python3 COMPONENTS Interpreter)
set(platoon_report_js_found ${Python3_Interpreter_FOUND})
foreach(f IN LISTS platoon_report_js_files)
  if(NOT EXISTS ${f})
    set(platoon_report_js_found FALSE)
  endif()
endforeach()
if(platoon_report_js_found)
  set(generated ${CMAKE_CURRENT_BINARY_DIR}/report_js.cpp)
  add_custom_command(OUTPUT ${generated}
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/cmake/embed_js.py ${generated} ${platoon_report_js}
    DEPENDS ${PROJECT_SOURCE_DIR}/cmake/embed_js.py ${platoon_report_js_files}
    COMMENT "Embedding the sweep report's JavaScript from js/node_modules")
  target_sources(platoon_sweep PRIVATE ${generated})
  target_include_directories(platoon_sweep PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  message(STATUS "platoon: the sweep report is interactive (Vega-Lite from js/node_modules)")
else()
  target_sources(platoon_sweep PRIVATE src/report_js_none.cpp)
  message(STATUS "platoon: js/node_modules not found (scripts/install-deps.sh): the sweep report is static")
endif()

# MPI (docs/sweeps.md): `mpirun -n R platoon-mpi sweep ...` shares the cases across ranks, with
# Debian's OpenMPI. AUTO builds platoon-mpi where OpenMPI is found, ON requires it, OFF skips it.
# Only src/mpi.cpp differs, so only it is compiled again (cli/CMakeLists.txt links it). (Not
# the old BOOL option PLATOON_MPI, which meant an MPI `platoon` and may linger in a build
# folder's cache.)
set(PLATOON_BUILD_MPI AUTO CACHE STRING "Build platoon-mpi, the sweep over MPI ranks: AUTO, ON or OFF")
set_property(CACHE PLATOON_BUILD_MPI PROPERTY STRINGS AUTO ON OFF)
string(TOUPPER "${PLATOON_BUILD_MPI}" platoon_mpi)
if(NOT platoon_mpi MATCHES "^(AUTO|ON|OFF|TRUE|FALSE|YES|NO|1|0)$")
  message(FATAL_ERROR "PLATOON_BUILD_MPI=${PLATOON_BUILD_MPI}: use AUTO, ON or OFF")
endif()
if(platoon_mpi STREQUAL "AUTO")
  find_package(MPI QUIET COMPONENTS CXX GLOBAL)  # GLOBAL: cli/ links it
elseif(platoon_mpi)
  find_package(MPI REQUIRED COMPONENTS CXX GLOBAL)
endif()
if(NOT platoon_mpi STREQUAL "AUTO" AND NOT platoon_mpi)
  message(STATUS "platoon: platoon-mpi not built (PLATOON_BUILD_MPI=${PLATOON_BUILD_MPI})")
elseif(MPI_CXX_FOUND)
  add_library(platoon_sweep_mpi OBJECT src/mpi.cpp)
  target_link_libraries(platoon_sweep_mpi PRIVATE platoon_sweep MPI::MPI_CXX)
  target_compile_definitions(platoon_sweep_mpi PRIVATE PLATOON_MPI=1)
  target_compile_options(platoon_sweep_mpi PRIVATE -ffp-contract=off)
  platoon_warnings(platoon_sweep_mpi)
  message(STATUS "platoon: platoon-mpi will be built (OpenMPI found)")
else()
  message(STATUS "platoon: OpenMPI not found (scripts/install-deps.sh): platoon-mpi not built")
endif()
