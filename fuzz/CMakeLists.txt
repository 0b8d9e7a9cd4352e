# What the fuzz targets check is a library of its own, so that tests/fuzz replays the corpus and
# every regression input with the ordinary build. The libFuzzer drivers need clang
# (-DPLATOON_FUZZ=ON, the `fuzz` preset; scripts/fuzz.sh runs them).
platoon_add_library(fuzz SOURCES src/checks.cpp DEPS platoon::io)

if(PLATOON_FUZZ)
  foreach(target fuzz_scenario fuzz_set_paths)
    add_executable(${target} src/${target}.cpp)
    target_link_libraries(${target} PRIVATE platoon::fuzz)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
    platoon_warnings(${target})
  endforeach()
endif()
