platoon_add_library(sweep
  SOURCES src/spec.cpp src/case.cpp src/outcome.cpp src/progress.cpp src/summary.cpp src/runner.cpp
          src/resume.cpp src/mpi.cpp src/report.cpp src/stream.cpp
          src/falsify_spec.cpp src/falsify_search.cpp src/falsify.cpp
  DEPS platoon::io platoon::proofs_numeric yaml-cpp nlohmann_json::nlohmann_json fmt::fmt)
# The falsifier's local searches (src/falsify_search.cpp): NLopt's derivative-free methods.
target_link_libraries(platoon_sweep PRIVATE NLopt::nlopt)
# identity.json records the version that started a sweep (src/resume.cpp).
target_compile_definitions(platoon_sweep PRIVATE PLATOON_VERSION="${PROJECT_VERSION}")

# -DPLATOON_MPI=ON: `mpirun -n R platoon sweep ...` shares the cases across ranks (docs/sweeps.md),
# with Debian's OpenMPI.
option(PLATOON_MPI "Build platoon sweep with MPI (OpenMPI)" OFF)
if(PLATOON_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
  target_link_libraries(platoon_sweep PUBLIC MPI::MPI_CXX)
  target_compile_definitions(platoon_sweep PRIVATE PLATOON_MPI=1)
endif()
