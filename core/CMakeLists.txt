platoon_add_library(core
  SOURCES src/reference.cpp src/controller.cpp src/trigger.cpp src/topology.cpp src/scenario.cpp src/platoon.cpp
  DEPS Eigen3::Eigen Boost::graph)
