# Installs the build tree into WORK_DIR/prefix, then builds and runs the consumer against it.
file(REMOVE_RECURSE ${WORK_DIR})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK_DIR}/prefix RESULT_VARIABLE r OUTPUT_QUIET)
if(r)
  message(FATAL_ERROR "install failed: ${r}")
endif()
# A sanitized build tree is consumed with the same flags (the installed libraries need them).
set(flags "")
if(SANITIZE)
  set(flags "-DCMAKE_CXX_FLAGS=-fsanitize=${SANITIZE} -fno-omit-frame-pointer"
            "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=${SANITIZE}" -DPLATOON_CONSUMER_COMMAND=OFF)
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${WORK_DIR}/build -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix
                        -DPLATOON_EXAMPLES_DIR=${EXAMPLES_DIR} ${flags} RESULT_VARIABLE r)
if(r)
  message(FATAL_ERROR "consumer configure failed: ${r}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK_DIR}/build --parallel 2 RESULT_VARIABLE r)
if(r)
  message(FATAL_ERROR "consumer build failed: ${r}")
endif()
execute_process(COMMAND ${WORK_DIR}/build/consumer RESULT_VARIABLE r)
if(r)
  message(FATAL_ERROR "consumer run failed: ${r}")
endif()
# The user's own command (built out of tree with platoon_add_cli): each of its plug-ins is
# listed, configurable by --set, validated by name (exit 2) and used. (Not in a sanitized
# build: see CMakeLists.txt.)
if(NOT SANITIZE)
set(mine ${WORK_DIR}/build/my_platoon)
function(expect_run code pattern)
  execute_process(COMMAND ${mine} ${ARGN} RESULT_VARIABLE r OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT code STREQUAL "any" AND NOT r EQUAL code)
    message(FATAL_ERROR "my_platoon ${ARGN}: exit ${r}, expected ${code}\n${out}\n${err}")
  endif()
  if(NOT "${out}${err}" MATCHES "${pattern}")
    message(FATAL_ERROR "my_platoon ${ARGN}: output lacks '${pattern}'\n${out}\n${err}")
  endif()
endfunction()
expect_run(0 "pd-consensus.*linear-drag.*speed-limit" --help)
expect_run(0 "controller.pd.k_p.*plant.drag.b" parameters)
expect_run(2 "controller.pd.k_p: must be in \\(0, 100\\]" show-config linear
           --set controller.family=pd-consensus --set controller.pd.k_p=-1)
expect_run(2 "plant.drag.b: must be in \\[0, 100000\\]" show-config linear --set plant.drag.b=-5)
expect_run(0 "faults.actuator_losses" faults)
expect_run(2 "faults.actuator_losses\\[0\\].efficiency: must be in \\[0, 1\\], got 2" show-config linear
           "--set=faults.actuator_losses=[{vehicle: 2, efficiency: 2, start: 1, end: 2}]")
expect_run(0 "actuator_losses:\n +- {vehicle: 2, efficiency: 0.25, start: 1, end: 2}" show-config
           linear "--set=faults.actuator_losses=[{vehicle: 2, efficiency: 0.25, start: 1, end: 2}]")
# (Exit 0 or 3: the built-in claims judge the example family too; the user's claim passes.)
expect_run(any "speed-limit +AV1 +max [^\n]* pass" verify linear --set controller.family=pd-consensus
           --set plant.kind=linear-drag --set plant.drag.b=80 --set controller.pd.k_d=3
           "--set=faults.actuator_losses=[{vehicle: 2, efficiency: 0.5, start: 1, end: 2}]"
           --set duration=3 --set metrics.t_settle=1 --json ${WORK_DIR}/verify.json)
expect_run(3 "speed-limit +AV1 +max [^\n]* FAIL" verify linear --set controller.family=pd-consensus
           --set reference.x.v0=45 --set duration=2 --set metrics.t_settle=1
           --json ${WORK_DIR}/verify-fail.json)
endif()
# The installed Python package imports and runs from the prefix's site-packages (docs/python.md).
if(PYTHON AND PYTHON_SITE)
  execute_process(
    COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${WORK_DIR}/prefix/${PYTHON_SITE} ${PYTHON} -c
            "import platoon; r = platoon.run(platoon.scenario('linear', duration=1, metrics__t_settle=0.5), record=False); assert len(r.fingerprint) == 16 and platoon.__file__.startswith('${WORK_DIR}/prefix')"
    RESULT_VARIABLE r)
  if(r)
    message(FATAL_ERROR "the installed Python package failed: ${r}")
  endif()
endif()
