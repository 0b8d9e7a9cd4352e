add_executable(platoon_bench bench_main.cpp bench_controller.cpp bench_queue.cpp bench_scenario.cpp alloc_counter.cpp)
target_link_libraries(platoon_bench PRIVATE platoon::rt_executor benchmark::benchmark)
platoon_warnings(platoon_bench)
if(PLATOON_BUILD_TESTS)
  # Smoke run: every benchmark once with a tiny minimum time, but for the two largest scaling
  # sizes (30 s each); asserts nothing but a clean exit. scripts/bench.sh runs them all.
  add_test(NAME bench_smoke COMMAND platoon_bench --benchmark_min_time=0.001 "--benchmark_filter=-N:(4096|10000)/")
  set_tests_properties(bench_smoke PROPERTIES LABELS bench TIMEOUT 900)
endif()
