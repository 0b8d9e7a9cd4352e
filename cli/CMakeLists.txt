set(PLATOON_CLI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp ${CMAKE_CURRENT_SOURCE_DIR}/commands.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/verify.cpp ${CMAKE_CURRENT_SOURCE_DIR}/sweep.cpp CACHE INTERNAL "")

# platoon_add_cli(name [sources...]): the `platoon` command with extra sources linked in. A
# user's own trigger policies, claims and integrators register themselves from their files, so
# they appear in the schema, `--policy`, `--compare`, `verify` and the help (docs/extending.md).
function(platoon_add_cli name)
  add_executable(${name} ${PLATOON_CLI_SOURCES} ${ARGN})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/cli)
  target_link_libraries(${name} PRIVATE platoon::io platoon::proofs_numeric platoon::sweep CLI11::CLI11
                                              fmt::fmt)
  platoon_warnings(${name})
endfunction()

platoon_add_cli(platoon)
