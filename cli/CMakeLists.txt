add_executable(platoon main.cpp commands.cpp verify.cpp)
target_link_libraries(platoon PRIVATE platoon::io platoon::proofs_numeric CLI11::CLI11 fmt::fmt)
platoon_warnings(platoon)
