platoon_add_library(io
  SOURCES src/scenario_io.cpp src/scenario_merge.cpp src/yaml_document.cpp src/output.cpp src/report.cpp src/plot.cpp
  DEPS platoon::rt_executor yaml-cpp nlohmann_json::nlohmann_json fmt::fmt)
