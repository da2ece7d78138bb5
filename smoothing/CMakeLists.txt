# Trajectory smoother (issue 4, seed section 2.2.2); see docs/smoothing.md.
target_sources(ompl_formation PRIVATE
  src/DiscreteDynamics.cpp
  src/DynamicsModel.cpp
  src/EulerDynamics.cpp
  src/ZohDynamics.cpp
  src/HeldInputDynamics.cpp
  src/IpoptSmoother.cpp
  src/SlpSmoother.cpp
  src/Smoother.cpp
  src/SmootherNlp.cpp
  src/StepInputs.cpp
  src/SmoothingCost.cpp
  src/TimeParameterization.cpp
  src/Trajectory.cpp
  src/TrajectoryVerifier.cpp
  src/TrajectoryWriter.cpp)
# GLPK stays private: only src/SlpSmoother.cpp includes glpk.h.
target_link_libraries(ompl_formation PRIVATE ${GLPK_LIBRARY})
target_include_directories(ompl_formation PRIVATE ${GLPK_INCLUDE_DIR})
