# Multi-phase optimal control (issue 6, seed chapter 4 and appendix A); see docs/ocp.md.
formation_add_module(ocp
  src/DoubleIntegrator.cpp
  src/GuessPerturbation.cpp
  src/HermiteSimpsonTranscription.cpp
  src/IpoptNlp.cpp
  src/LinearFunction.cpp
  src/MinimumTimeBound.cpp
  src/MultiPhaseProblem.cpp
  src/OcpResultWriter.cpp
  src/OcpScenarioLoader.cpp
  src/OcpSolver.cpp
  src/PathConstraintCheck.cpp
  src/Phase.cpp
  src/PhaseGuess.cpp
  src/PhaseTrajectory.cpp
  src/SquaredDistanceFunction.cpp)
# No state space of formations: only the shared file conventions (common), Eigen and Ipopt.
target_link_libraries(ompl_formation_ocp
  PUBLIC ompl_formation::common Eigen3::Eigen
  PRIVATE yaml-cpp PkgConfig::IPOPT)
formation_use_common_private(ompl_formation_ocp)
