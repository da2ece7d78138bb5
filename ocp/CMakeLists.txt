# Multi-phase optimal control (issue 6, seed chapter 4 and appendix A); see docs/ocp.md.
target_sources(ompl_formation PRIVATE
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
