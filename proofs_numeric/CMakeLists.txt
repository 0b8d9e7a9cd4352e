platoon_add_library(proofs_numeric
  SOURCES src/claims.cpp src/numerics.cpp
  DEPS platoon::rt_executor Eigen3::Eigen Boost::graph)
