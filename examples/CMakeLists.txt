# The worked example of docs/extending.md: a trigger policy outside the built-in set, linked
# into a `platoon` binary of its own and tested in tests/examples/.
platoon_add_cli(platoon_examples policies/relative_threshold.cpp)
