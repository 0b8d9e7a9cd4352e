# The worked examples of docs/extending.md: a trigger policy, a controller family with constants,
# a plant with a parameter and a fault model, outside the built-in set, linked into a `platoon` binary of their
# own and tested in tests/examples/.
set(PLATOON_EXAMPLE_SOURCES policies/relative_threshold.cpp controllers/pd_consensus.cpp
                            plants/linear_drag.cpp faults/actuator_losses.cpp)
platoon_add_cli(platoon_examples ${PLATOON_EXAMPLE_SOURCES})
# The same policy in a Python package of its own (docs/python.md "Your own code"), tested in
# tests/CMakeLists.txt (python_example_own_policy).
if(COMMAND platoon_add_python_module)
  platoon_add_python_module(platoon_examples_python ${CMAKE_CURRENT_BINARY_DIR}/python
                            policies/relative_threshold.cpp)
endif()
