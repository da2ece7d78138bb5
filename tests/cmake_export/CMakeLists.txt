# Proves the exported package: installs the project to a scratch prefix, then configures, builds and
# runs a separate consumer project that uses find_package(ompl_formation).
add_test(NAME test_cmake_export
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DCONSUMER_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/export_check
    -DSCENARIO=${PROJECT_SOURCE_DIR}/scenarios/simple_maneuver.yaml
    # The project's compiler, and under FORMATION_SANITIZE its runtime (cmake/FormationSanitize.cmake).
    -DCXX=${CMAKE_CXX_COMPILER} "-DLINK_FLAGS=${FORMATION_SANITIZE_LINK_FLAGS}"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckExport.cmake)
