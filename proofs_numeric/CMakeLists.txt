platoon_add_library(proofs_numeric
  SOURCES src/claim.cpp src/verification.cpp src/numerics.cpp src/random_case.cpp
          src/claims/c1_zeno.cpp src/claims/c2_hold_error.cpp src/claims/c3_uub.cpp
          src/claims/c3_trend.cpp src/claims/c4_lyapunov.cpp src/claims/c5_topology.cpp
          src/claims/c6_safety.cpp src/claims/c7_string.cpp
          src/claims/c7_frequency.cpp src/claims/bounds.cpp src/string_stability.cpp
          src/certified/arb_matrix.cpp src/certified/certified_loop.cpp
          src/certified/certified_verdict.cpp src/certified/event_zeno.cpp
          src/certified/generator_sum.cpp
          src/certified/loop_assembly.cpp
          src/certified/linear_reach.cpp src/certified/validate.cpp
          src/certified/zeno_bound.cpp
  DEPS platoon::rt_executor Eigen3::Eigen Boost::graph fmt::fmt)
# The certified reachability (src/certified/, docs/certification.md): Arb's ball arithmetic.
# Private, by path: a consumer of the installed package links it without finding it.
target_include_directories(platoon_proofs_numeric PRIVATE ${ARB_INCLUDE_DIR})
target_link_libraries(platoon_proofs_numeric PRIVATE ${ARB_LIBRARY} ${FLINT_LIBRARY})
