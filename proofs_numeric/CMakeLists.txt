platoon_add_library(proofs_numeric
  SOURCES src/claims.cpp src/numerics.cpp src/random_case.cpp
  DEPS platoon::rt_executor Eigen3::Eigen Boost::graph fmt::fmt)
