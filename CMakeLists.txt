cmake_minimum_required(VERSION 3.16)
project(ompl_formation VERSION 0.1.0 LANGUAGES CXX)

# C++17 is passed explicitly: Debian's ompl.pc advertises c++14.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(FormationDependencies)
include(FormationWarnings)
include(FormationSanitize)

include(FormationModule)

# One library per module (cmake/FormationModule.cmake), in the order of their layers; the umbrella
# ompl_formation::ompl_formation links them all and is what users and the programs link.
add_subdirectory(common)
add_subdirectory(spaces)
add_subdirectory(planners)
add_subdirectory(smoothing)
add_subdirectory(ocp)

add_library(ompl_formation INTERFACE)
add_library(ompl_formation::ompl_formation ALIAS ompl_formation)
target_link_libraries(ompl_formation INTERFACE
  ompl_formation::common ompl_formation::spaces ompl_formation::planners
  ompl_formation::smoothing ompl_formation::ocp)
formation_write_module_graph(${PROJECT_BINARY_DIR}/module_dependencies.txt)

add_subdirectory(apps)
add_subdirectory(benchmarks)

include(FormationInstall)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
