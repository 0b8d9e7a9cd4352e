platoon_add_test(test_proofs_numeric
  SOURCES test_numerics.cpp test_claims.cpp test_random_topologies.cpp test_string_stability.cpp
          test_linear_reach.cpp test_certified_loop.cpp test_event_zeno.cpp
  LIBS platoon::proofs_numeric platoon::io rapidcheck rapidcheck_gtest LABELS proofs_numeric
  ENV "${PLATOON_RC_PARAMS}")  # tests/CMakeLists.txt: 100 cases per property, 25 under ASan
target_compile_definitions(test_proofs_numeric PRIVATE PLATOON_BINARY="$<TARGET_FILE:platoon>"
                                                   PLATOON_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_proofs_numeric platoon)
# test_linear_reach.cpp tests the certified sums' internals with Arb's balls.
target_include_directories(test_proofs_numeric PRIVATE ${ARB_INCLUDE_DIR})
target_link_libraries(test_proofs_numeric PRIVATE ${ARB_LIBRARY} ${FLINT_LIBRARY})
