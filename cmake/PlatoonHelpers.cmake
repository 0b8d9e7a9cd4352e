# Warnings are PRIVATE: consumers of the installed package never inherit them.
function(platoon_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  # GCC and Clang note that a 32-byte vector's calling convention depends on AVX wherever a
  # function with one is instantiated. simd::Lanes4 only crosses always-inlined functions
  # (core/simd.hpp, core/src/controller.cpp), so no call ever uses that convention; the note
  # is noise here (and the public headers instantiate none, so users never see it).
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE -Wno-psabi)
  endif()
  if(PLATOON_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# platoon_add_library(name [sources...] DEPS ...): a module library with include/ as its
# public include path and an alias platoon::<name>.
function(platoon_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(platoon_${name} ${ARG_SOURCES})
  add_library(platoon::${name} ALIAS platoon_${name})
  set_target_properties(platoon_${name} PROPERTIES EXPORT_NAME ${name} POSITION_INDEPENDENT_CODE ON)
  target_include_directories(platoon_${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(platoon_${name} PUBLIC ${ARG_DEPS})
  target_compile_features(platoon_${name} PUBLIC cxx_std_20)
  # No fused multiply-adds, even under a user's -march: results must not depend on the CPU or
  # on the instruction set the hot loops were dispatched to (core/isa.hpp).
  target_compile_options(platoon_${name} PRIVATE -ffp-contract=off)
  platoon_warnings(platoon_${name})
endfunction()

# platoon_add_test(name SOURCES ... LIBS ... [LABELS ...] [ENV VAR=value ...]): one GoogleTest
# executable registered with ctest; ENV is set for every test in it (e.g. RC_PARAMS).
function(platoon_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS;ENV" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  platoon_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${ARG_LABELS}"
                       ENVIRONMENT "${ARG_ENV}")
endfunction()
