# The worked example of docs/extending.md: a trigger policy outside the built-in set, linked
# into a `platoon` binary of its own and tested in tests/examples/.
platoon_add_cli(platoon_examples policies/relative_threshold.cpp)
# The same policy in a Python package of its own (docs/python.md "Your own code"), tested in
# tests/CMakeLists.txt (python_example_own_policy).
if(COMMAND platoon_add_python_module)
  platoon_add_python_module(platoon_examples_python ${CMAKE_CURRENT_BINARY_DIR}/python
                            policies/relative_threshold.cpp)
endif()
