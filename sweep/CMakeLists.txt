platoon_add_library(sweep
  SOURCES src/spec.cpp src/case.cpp src/outcome.cpp src/progress.cpp src/summary.cpp src/runner.cpp
  DEPS platoon::io platoon::proofs_numeric yaml-cpp nlohmann_json::nlohmann_json fmt::fmt)
