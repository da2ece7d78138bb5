target_sources(ompl_formation PRIVATE
  src/AbsolutePointingConstraint.cpp
  src/AtomicFile.cpp
  src/CollisionConstraint.cpp
  src/ConstraintModel.cpp
  src/FormationConstraintModel.cpp
  src/FormationMotion.cpp
  src/FormationMotionValidator.cpp
  src/FormationProjection.cpp
  src/FormationSetup.cpp
  src/FormationSnapshot.cpp
  src/FormationStateSpace.cpp
  src/FormationValidityChecker.cpp
  src/JsonWriter.cpp
  src/PlaneConstraintModel.cpp
  src/PlaneSetup.cpp
  src/PointingConstraint.cpp
  src/ProblemFile.cpp
  src/RelativePointingConstraint.cpp
  src/ConstrainedSetup.cpp
  src/Scenario.cpp
  src/ScenarioError.cpp
  src/ScenarioLoader.cpp
  src/SpatialGrid.cpp
  src/YamlReader.cpp)

# Private headers of the module (YamlReader) are shared with the other modules of the library.
target_include_directories(ompl_formation PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
