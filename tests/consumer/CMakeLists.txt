# A downstream project: find the installed platoon package and link platoon::core.
cmake_minimum_required(VERSION 3.25)
project(platoon_consumer CXX)
find_package(platoon REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE platoon::core)
