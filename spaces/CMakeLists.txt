# The problem: formation state space, constraints, validity and motion checking, scenario files.
formation_add_module(spaces
  src/AbsolutePointingConstraint.cpp
  src/CollisionConstraint.cpp
  src/ConstrainedSetup.cpp
  src/ConstraintModel.cpp
  src/FormationConstraintModel.cpp
  src/FormationMotion.cpp
  src/FormationMotionValidator.cpp
  src/FormationProjection.cpp
  src/FormationSetup.cpp
  src/FormationSnapshot.cpp
  src/FormationStateSpace.cpp
  src/FormationValidityChecker.cpp
  src/PlaneConstraintModel.cpp
  src/PlaneSetup.cpp
  src/PointingConstraint.cpp
  src/ProblemFile.cpp
  src/RelativePointingConstraint.cpp
  src/Scenario.cpp
  src/ScenarioLoader.cpp
  src/SpatialGrid.cpp)
formation_link_ompl(ompl_formation_spaces)
target_link_libraries(ompl_formation_spaces
  PUBLIC ompl_formation::common Eigen3::Eigen
  PRIVATE yaml-cpp)
formation_use_common_private(ompl_formation_spaces)
