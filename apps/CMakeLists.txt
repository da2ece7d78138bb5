# Command-line glue the programs share (docs/architecture.md): the command line and its exit codes, the
# locked result directory, progress output. What users of the library would want lives in the modules.
# MPI is optional: formation-benchmark splits its runs over ranks and formation-plan its smoothing
# (MpiSpacecraftExchange); without it both still read the launcher's rank variables (LauncherRanks).
option(FORMATION_WITH_MPI "Build the programs with MPI if found" ON)
if(FORMATION_WITH_MPI)
  find_package(MPI COMPONENTS CXX QUIET)
endif()
add_library(formation_app_support STATIC
  support/src/CommandLine.cpp
  support/src/LauncherRanks.cpp
  support/src/MpiSpacecraftExchange.cpp
  support/src/OutputDirectory.cpp
  support/src/ProgressLog.cpp)
target_include_directories(formation_app_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(formation_app_support PUBLIC ompl_formation::ompl_formation Boost::program_options)
set(FORMATION_HAVE_MPI ${MPI_CXX_FOUND} CACHE INTERNAL "whether the programs are built with MPI (tests/apps)")
if(MPI_CXX_FOUND)
  target_compile_definitions(formation_app_support PRIVATE FORMATION_WITH_MPI)
  target_link_libraries(formation_app_support PRIVATE MPI::MPI_CXX)
  message(STATUS "formation-plan, formation-benchmark: MPI found (${MPI_CXX_LIBRARY_VERSION_STRING})")
else()
  message(STATUS "formation-plan, formation-benchmark: without MPI (ranks from launcher variables only)")
endif()
formation_set_warnings(formation_app_support)


add_executable(formation-plan formation-plan.cpp)
target_link_libraries(formation-plan PRIVATE formation_app_support formation_viewer Boost::program_options)
formation_set_warnings(formation-plan)

include(${CMAKE_CURRENT_SOURCE_DIR}/OcpCMake.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/BenchmarkCMake.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/ViewerCMake.cmake)
