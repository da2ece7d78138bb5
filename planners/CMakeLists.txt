# ConnectorRRT and its local connectors (seed chapter 3), the planner registry.
formation_add_module(planners
  src/ConnectorRRT.cpp
  src/CountingGoalState.cpp
  src/CountingStateSampler.cpp
  src/DirectConnector.cpp
  src/GramCholesky.cpp
  src/LocalConnector.cpp
  src/ParamRange.cpp
  src/PlannerRegistry.cpp
  src/PolytopeProjection.cpp
  src/PotentialConnector.cpp
  src/RandomConnector.cpp
  src/SparseGramFactor.cpp)
target_link_libraries(ompl_formation_planners PUBLIC ompl_formation::spaces)
