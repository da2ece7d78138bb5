# Installs the library, its headers, the programs and a relocatable package config for
# find_package(ompl_formation).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

get_property(formation_modules GLOBAL PROPERTY FORMATION_MODULES)
list(TRANSFORM formation_modules PREPEND ompl_formation_ OUTPUT_VARIABLE formation_module_targets)
install(TARGETS ompl_formation ${formation_module_targets} EXPORT ompl_formationTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
foreach(module ${formation_modules})
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${module}/
    DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ompl_formation/${module}
    FILES_MATCHING PATTERN "*.h" PATTERN "src" EXCLUDE)
endforeach()
# The programs, in bin/ next to lib/ (found through their RPATH wherever the prefix goes), exported
# as ompl_formation::formation-plan etc. so that a consumer's build can run them; the plotting
# scripts as formation-plot-trajectory and formation-plot-ocp.
set(formation_programs formation-plan formation-view formation-benchmark formation-ocp)
set_target_properties(${formation_programs} PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS ${formation_programs} EXPORT ompl_formationTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(PROGRAMS ${PROJECT_SOURCE_DIR}/scripts/plot_trajectory.py DESTINATION ${CMAKE_INSTALL_BINDIR}
  RENAME formation-plot-trajectory)
install(PROGRAMS ${PROJECT_SOURCE_DIR}/scripts/plot_ocp.py DESTINATION ${CMAKE_INSTALL_BINDIR}
  RENAME formation-plot-ocp)
install(EXPORT ompl_formationTargets NAMESPACE ompl_formation::
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ompl_formation)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/ompl_formationConfig.cmake.in
  ${PROJECT_BINARY_DIR}/ompl_formationConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ompl_formation)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/ompl_formationConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/ompl_formationConfig.cmake
  ${PROJECT_BINARY_DIR}/ompl_formationConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ompl_formation)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenarios/ DESTINATION ${CMAKE_INSTALL_DATADIR}/ompl_formation/scenarios
  FILES_MATCHING PATTERN "*.yaml")
# The viewer template where formation-view and formation-plan look for it (share/ompl_formation/viewer
# beside bin/, docs/viewer.md).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/apps/viewer/template/ DESTINATION ${FORMATION_VIEWER_INSTALL_SUBDIR})
