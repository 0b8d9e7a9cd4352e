set(PLATOON_CLI_DIR ${CMAKE_CURRENT_SOURCE_DIR} CACHE INTERNAL "the command's own sources")
include(${PROJECT_SOURCE_DIR}/cmake/platoonCli.cmake)

# The command's sources, compiled once for every binary of this tree that links them
# (platoon_add_cli): a plug-in's registration lives in its own file, so the objects are the same.
add_library(platoon_cli_objects OBJECT ${PLATOON_CLI_SOURCES})
target_include_directories(platoon_cli_objects PRIVATE ${PLATOON_CLI_DIR})
target_link_libraries(platoon_cli_objects PRIVATE platoon::io platoon::proofs_numeric platoon::sweep
                                                  CLI11::CLI11 fmt::fmt)
platoon_warnings(platoon_cli_objects)

platoon_add_cli(platoon)

# `platoon-mpi` (docs/sweeps.md): the same command with sweep/src/mpi.cpp compiled with MPI.
# Its objects come before the libraries on the link line, and they define every external symbol
# the one-rank branch of mpi.cpp does (platoon/sweep/mpi.hpp's and detail::run_mpi of
# src/execution.hpp), so the linker never takes libplatoon_sweep.a's one-rank mpi.cpp.o: an
# archive member is taken only for a symbol still undefined (the libraries are static here).
# scripts/mpi_smoke.sh fails if a second rank gets no case.
if(TARGET platoon_sweep_mpi)
  platoon_add_cli(platoon-mpi $<TARGET_OBJECTS:platoon_sweep_mpi>)
  target_link_libraries(platoon-mpi PRIVATE MPI::MPI_CXX)
endif()
