# Command-line glue the programs share (docs/architecture.md): the command line and its exit codes, the
# locked result directory, progress output. What users of the library would want lives in the modules.
add_library(formation_app_support STATIC
  support/src/CommandLine.cpp
  support/src/OutputDirectory.cpp
  support/src/ProgressLog.cpp)
target_include_directories(formation_app_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(formation_app_support PUBLIC ompl_formation::ompl_formation Boost::program_options)
formation_set_warnings(formation_app_support)


add_executable(formation-plan formation-plan.cpp)
target_link_libraries(formation-plan PRIVATE formation_app_support formation_viewer Boost::program_options)
formation_set_warnings(formation-plan)

include(${CMAKE_CURRENT_SOURCE_DIR}/OcpCMake.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/BenchmarkCMake.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/ViewerCMake.cmake)
