set(PLATOON_CLI_DIR ${CMAKE_CURRENT_SOURCE_DIR} CACHE INTERNAL "the command's own sources")
include(${PROJECT_SOURCE_DIR}/cmake/platoonCli.cmake)

platoon_add_cli(platoon)
