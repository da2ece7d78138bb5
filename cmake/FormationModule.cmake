# One shared library per module, so that the build enforces the layers of docs/architecture.md.
#
# formation_add_module(MODULE SOURCES...) creates ompl_formation_MODULE (exported and aliased as
# ompl_formation::MODULE). Its public include root holds only ompl_formation/MODULE: a module sees
# another module's headers only when it links that module, so an include across the layers that the
# CMakeLists files do not declare fails to compile.
function(formation_add_module module)
  set(target ompl_formation_${module})
  add_library(${target} SHARED ${ARGN})
  add_library(ompl_formation::${module} ALIAS ${target})
  set_target_properties(${target} PROPERTIES
    VERSION ${PROJECT_VERSION} SOVERSION 0 EXPORT_NAME ${module}
    # The modules find each other next to themselves once installed, whatever the prefix.
    INSTALL_RPATH "$ORIGIN")
  target_compile_features(${target} PUBLIC cxx_std_17)

  set(root "${PROJECT_BINARY_DIR}/include/${module}")
  file(MAKE_DIRECTORY "${root}/ompl_formation")
  if(NOT EXISTS "${root}/ompl_formation/${module}")
    file(CREATE_LINK "${PROJECT_SOURCE_DIR}/${module}" "${root}/ompl_formation/${module}" SYMBOLIC)
  endif()
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${root}>
    $<INSTALL_INTERFACE:include>)
  formation_set_warnings(${target})
  set_property(GLOBAL APPEND PROPERTY FORMATION_MODULES ${module})
endfunction()

# formation_use_common_private(TARGET): the private headers of common/ (YamlReader, IpoptSession), for
# the modules that read YAML or run Ipopt. Never part of an installed interface.
function(formation_use_common_private target)
  target_include_directories(${target} PRIVATE "${PROJECT_SOURCE_DIR}/common/src")
endfunction()

# formation_write_module_graph(FILE) writes, per module, the project modules it links directly
# ("planners: spaces"), for the test that keeps docs/architecture.md's table true.
function(formation_write_module_graph file)
  get_property(modules GLOBAL PROPERTY FORMATION_MODULES)
  set(text "")
  foreach(module ${modules})
    get_target_property(links ompl_formation_${module} LINK_LIBRARIES)
    set(deps "")
    foreach(link ${links})
      if(link MATCHES "^ompl_formation::(.+)$")
        list(APPEND deps ${CMAKE_MATCH_1})
      endif()
    endforeach()
    list(JOIN deps " " deps)
    string(APPEND text "${module}: ${deps}\n")
  endforeach()
  file(WRITE ${file} "${text}")
endfunction()
