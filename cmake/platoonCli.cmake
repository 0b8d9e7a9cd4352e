# platoon_add_cli(name [sources...]): the `platoon` command with extra sources linked in. A
# user's own trigger policies, controller families, plants, claims and integrators register
# themselves from their files, so they appear in the schema, `--set`, `platoon parameters`,
# `--policy`, `--compare`, `verify` and the help (docs/extending.md). One definition for the
# build tree (cli/CMakeLists.txt) and the installed package (platoonConfig.cmake):
# PLATOON_CLI_DIR is where the command's own sources are.
set(PLATOON_CLI_SOURCES ${PLATOON_CLI_DIR}/main.cpp ${PLATOON_CLI_DIR}/commands.cpp
                        ${PLATOON_CLI_DIR}/verify.cpp ${PLATOON_CLI_DIR}/sweep.cpp
                        ${PLATOON_CLI_DIR}/falsify.cpp ${PLATOON_CLI_DIR}/faults.cpp
                        ${PLATOON_CLI_DIR}/certify.cpp)
function(platoon_add_cli name)
  if(TARGET platoon_cli_objects)
    # This build tree compiles the command's sources once (cli/CMakeLists.txt) for `platoon`,
    # `platoon-mpi` and the examples' binary; an installed package compiles them here.
    add_executable(${name} $<TARGET_OBJECTS:platoon_cli_objects> ${ARGN})
  else()
    add_executable(${name} ${PLATOON_CLI_SOURCES} ${ARGN})
  endif()
  target_include_directories(${name} PRIVATE ${PLATOON_CLI_DIR})
  target_link_libraries(${name} PRIVATE platoon::io platoon::proofs_numeric platoon::sweep
                                        CLI11::CLI11 fmt::fmt)
  if(COMMAND platoon_warnings)  # this project's warning flags; a user's build keeps its own
    platoon_warnings(${name})
  endif()
endfunction()
