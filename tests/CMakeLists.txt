include(GoogleTest)

# rapidcheck: an explicit case count per property (not the library default). 100, and 25 in a
# sanitizer build: there the cases look for memory errors and undefined behaviour in the code
# they run, which 25 random platoons reach as 100 do (the two RandomTopology properties took
# 226 s under ASan at 100, 2026-12-18); the release build checks each property on all 100.
if(PLATOON_SANITIZE)
  set(PLATOON_RC_PARAMS "RC_PARAMS=max_success=25")
else()
  set(PLATOON_RC_PARAMS "RC_PARAMS=max_success=100")
endif()

platoon_add_test(test_core
  SOURCES core/test_reference.cpp core/test_noise.cpp core/test_rbf.cpp core/test_simd.cpp core/test_controller.cpp core/test_reference_rhs.cpp
          core/test_trigger.cpp core/test_lti_plant.cpp core/test_topology.cpp core/test_scenario.cpp core/test_work_estimate.cpp
  LIBS platoon::core LABELS core)

platoon_add_test(test_rt_executor
  SOURCES rt_executor/test_event_queue.cpp rt_executor/test_channel.cpp rt_executor/test_executor.cpp
          rt_executor/test_fast_nvector.cpp rt_executor/test_faults.cpp
          rt_executor/test_controllers.cpp rt_executor/test_conformance.cpp rt_executor/test_lti.cpp rt_executor/test_continuous.cpp
  LIBS platoon::rt_executor rapidcheck rapidcheck_gtest LABELS rt_executor
  ENV "${PLATOON_RC_PARAMS}")

platoon_add_test(test_io
  SOURCES io/test_scenario_io.cpp io/test_fingerprints.cpp io/test_noise_free.cpp io/test_output.cpp
          io/test_fault_conformance.cpp io/test_arch_platoon.cpp io/test_tabuada.cpp
  LIBS platoon::io LABELS io)
target_compile_definitions(test_io PRIVATE PLATOON_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                           PLATOON_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/io/data")
# The same fingerprints and positions from the SSE2 code path on a CPU that has AVX2
# (core/isa.hpp: the dispatched versions must agree bit for bit).
add_test(NAME fingerprints_sse2
         COMMAND test_io --gtest_filter=*Fingerprint*:NoiseFree.*)
set_tests_properties(fingerprints_sse2 PROPERTIES ENVIRONMENT "PLATOON_ISA=sse2" LABELS io)
target_include_directories(test_io PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/io)

platoon_add_test(test_cli
  SOURCES cli/test_cli.cpp cli/test_hostile_input.cpp cli/test_sweep_cli.cpp
          cli/test_falsify_cli.cpp cli/test_certify_cli.cpp
  LIBS platoon::io nlohmann_json::nlohmann_json LABELS cli)
target_compile_definitions(test_cli PRIVATE PLATOON_BINARY="$<TARGET_FILE:platoon>" PLATOON_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_cli platoon)

add_subdirectory(proofs_numeric)

platoon_add_test(test_sweep
  SOURCES sweep/test_sweep.cpp sweep/test_falsify.cpp
  LIBS platoon::sweep LABELS sweep)
target_compile_definitions(test_sweep PRIVATE PLATOON_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(test_sweep PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/io)

# scripts/robustness.py (the fault matrix of docs/robustness.md) works end to end: two cells.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME robustness_matrix_smoke
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/robustness.py --smoke
            --binary $<TARGET_FILE:platoon> --out ${CMAKE_CURRENT_BINARY_DIR}/robustness-smoke)
  set_tests_properties(robustness_matrix_smoke PROPERTIES LABELS scripts TIMEOUT 120)
  # Run as the README shows it, the script writes out/robustness/, not docs/ (--update-docs).
  add_test(NAME scripts_leave_docs_alone
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_script_outputs.py
            $<TARGET_FILE:platoon> ${CMAKE_CURRENT_BINARY_DIR}/scripts-default-out)
  set_tests_properties(scripts_leave_docs_alone PROPERTIES LABELS scripts TIMEOUT 120)
  # examples/benchmarks/arch-plad01.yaml is what scripts/arch_platoon.py writes (its source).
  add_test(NAME arch_platoon_yaml_is_the_scripts
    COMMAND sh -c "${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/arch_platoon.py ${CMAKE_CURRENT_BINARY_DIR}/arch-platoon > /dev/null && cmp ${CMAKE_CURRENT_BINARY_DIR}/arch-platoon/arch-plad01.yaml ${PROJECT_SOURCE_DIR}/examples/benchmarks/arch-plad01.yaml && cmp ${CMAKE_CURRENT_BINARY_DIR}/arch-platoon/arch-plan01.yaml ${PROJECT_SOURCE_DIR}/examples/benchmarks/arch-plan01.yaml && cmp ${CMAKE_CURRENT_BINARY_DIR}/arch-platoon/arch-plaa01.yaml ${PROJECT_SOURCE_DIR}/examples/benchmarks/arch-plaa01.yaml")
  set_tests_properties(arch_platoon_yaml_is_the_scripts PROPERTIES LABELS scripts)
  # The numbers the docs quote, rerun (scripts/doc_numbers.yaml; the entries marked fast). Not
  # under the sanitizers: a slowed binary prints the same digits, and the suite already runs
  # these scenarios there.
  if(NOT PLATOON_SANITIZE)
    add_test(NAME check_docs_fast
      COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check_docs.py --fast -j 1
              --binary $<TARGET_FILE:platoon>)
    set_tests_properties(check_docs_fast PROPERTIES LABELS scripts TIMEOUT 300)
  endif()
  # The checker is code under test: a table with a wrong digit, a quote the doc lacks and a
  # malformed entry must each fail it.
  add_test(NAME check_docs_fails_on_a_wrong_number
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_check_docs.py
            ${PROJECT_SOURCE_DIR}/scripts/check_docs.py $<TARGET_FILE:platoon>)
  set_tests_properties(check_docs_fails_on_a_wrong_number PROPERTIES LABELS scripts TIMEOUT 120)
endif()

# The interactive sweep report in headless Chromium (puppeteer-core from js/node_modules): every
# chart rendered, a hover shows a case, a failing case's link resolves, the policy filter works;
# screenshots in build/<preset>/artifacts/report (docs/sweeps.md, "The report").
add_test(NAME report_in_browser
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/report/run_browser_test.sh $<TARGET_FILE:platoon>
          ${PROJECT_BINARY_DIR}/artifacts/report)
set_tests_properties(report_in_browser PROPERTIES LABELS cli SKIP_RETURN_CODE 77 TIMEOUT 180)

# The fuzz targets' seeds and every input they found, replayed (fuzz/, docs/robustness.md).
platoon_add_test(test_fuzz_replay
  SOURCES fuzz/test_fuzz_replay.cpp
  LIBS platoon::fuzz LABELS fuzz)
target_compile_definitions(test_fuzz_replay PRIVATE PLATOON_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(test_fuzz_replay PRIVATE ${PROJECT_SOURCE_DIR}/sweep/src)

# The installed package works for a consumer: install into a scratch prefix, then configure and
# build tests/consumer against it with find_package(platoon).
add_test(NAME package_consumer
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer-work "-DSANITIZE=${PLATOON_SANITIZE}"
          -DEXAMPLES_DIR=${PROJECT_SOURCE_DIR}/examples
          "-DPYTHON=$<$<TARGET_EXISTS:platoon_python>:${Python3_EXECUTABLE}>"
          "-DPYTHON_SITE=$<$<TARGET_EXISTS:platoon_python>:${PLATOON_PYTHON_INSTALL_DIR}>"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.cmake)
set_tests_properties(package_consumer PROPERTIES LABELS package TIMEOUT 300)

# The worked example policy of docs/extending.md, linked in as a user would link theirs.
platoon_add_test(test_examples
  SOURCES examples/test_relative_threshold.cpp examples/test_extension_examples.cpp
          rt_executor/test_conformance.cpp io/test_fault_conformance.cpp
          ${PROJECT_SOURCE_DIR}/examples/policies/relative_threshold.cpp
          ${PROJECT_SOURCE_DIR}/examples/controllers/pd_consensus.cpp
          ${PROJECT_SOURCE_DIR}/examples/plants/linear_drag.cpp
          ${PROJECT_SOURCE_DIR}/examples/faults/actuator_losses.cpp
  LIBS platoon::proofs_numeric platoon::io LABELS examples)
target_compile_definitions(test_examples PRIVATE PLATOON_BINARY="$<TARGET_FILE:platoon>"
                           PLATOON_EXAMPLES_BINARY="$<TARGET_FILE:platoon_examples>")
add_dependencies(test_examples platoon platoon_examples)

# The Python module (python/, docs/python.md): its pytest suite and the two examples, headless.
if(TARGET platoon_python)
  set(_py_env "PYTHONPATH=${PLATOON_PYTHON_DIR}" "PLATOON_BINARY=$<TARGET_FILE:platoon>"
              "PLATOON_SOURCE_DIR=${PROJECT_SOURCE_DIR}" "MPLBACKEND=Agg")
  add_test(NAME python_tests
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/python/tests)
  add_test(NAME python_example_table1_fig3
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/table1_fig3.py
            --out ${CMAKE_CURRENT_BINARY_DIR}/py-table1-fig3)
  add_test(NAME python_example_sweep_tradeoff
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/sweep_tradeoff.py
            --out ${CMAKE_CURRENT_BINARY_DIR}/py-sweep-tradeoff --jobs 2)
  set_tests_properties(python_tests python_example_table1_fig3 python_example_sweep_tradeoff
    PROPERTIES LABELS python ENVIRONMENT "${_py_env}" TIMEOUT 300)
  # A user's own policy linked into their package (examples/CMakeLists.txt): listed, run, and
  # the same run as the example CLI's.
  add_test(NAME python_example_own_policy
    COMMAND ${Python3_EXECUTABLE} -c "
import json, subprocess, sys, tempfile, platoon
assert 'relative-threshold' in platoon.policies(), platoon.policies()
s = platoon.scenario('linear', duration=4, metrics__t_settle=2, trigger__policy='relative-threshold')
r = platoon.run(s, record=False)
out = tempfile.mkdtemp() + '/run'
subprocess.run([sys.argv[1], 'run', 'linear', '--set', 'duration=4', '--set', 'metrics.t_settle=2',
                '--set', 'trigger.policy=relative-threshold', '--out', out, '-q'], check=True)
assert r.fingerprint == json.load(open(out + '/summary.json'))['fingerprint']
print('own policy from Python: fingerprint', r.fingerprint)
" $<TARGET_FILE:platoon_examples>)
  set_tests_properties(python_example_own_policy PROPERTIES LABELS python TIMEOUT 120
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/examples/python")
  # The examples must say they wrote their figures (each exits non-zero on any error).
  set_tests_properties(python_example_table1_fig3 PROPERTIES
    PASS_REGULAR_EXPRESSION "wrote .*fig3.png")
  set_tests_properties(python_example_sweep_tradeoff PROPERTIES
    PASS_REGULAR_EXPRESSION "wrote .*tradeoff.png")
endif()
