# Trajectory smoother (issue 4, seed section 2.2.2); see docs/smoothing.md.
formation_add_module(smoothing
  src/DiscreteDynamics.cpp
  src/DynamicsModel.cpp
  src/EulerDynamics.cpp
  src/ZohDynamics.cpp
  src/HeldInputDynamics.cpp
  src/InteriorPointQp.cpp
  src/IpoptSmoother.cpp
  src/PathSmoothing.cpp
  src/PathWriter.cpp
  src/ProgramLp.cpp
  src/SlpSmoother.cpp
  src/ScpSmoother.cpp
  src/ScpSubproblem.cpp
  src/StageKktSolver.cpp
  src/Smoother.cpp
  src/SmootherRegistry.cpp
  src/SmoothingProgram.cpp
  src/SparseRowIndex.cpp
  src/IpoptSmoothingNlp.cpp
  src/StepInputs.cpp
  src/SmoothingCost.cpp
  src/SmoothingResult.cpp
  src/SmoothingOutcome.cpp
  src/TimeParameterization.cpp
  src/Trajectory.cpp
  src/TrajectoryVerifier.cpp
  src/TrajectoryWriter.cpp)
# Ipopt and GLPK stay private: only the solver adapters in src/ include them.
target_link_libraries(ompl_formation_smoothing
  PUBLIC ompl_formation::spaces
  PRIVATE PkgConfig::IPOPT ${GLPK_LIBRARY})
target_include_directories(ompl_formation_smoothing PRIVATE ${GLPK_INCLUDE_DIR})
formation_use_common_private(ompl_formation_smoothing)
