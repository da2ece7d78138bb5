# The 3D viewer (issue 17, docs/viewer.md): the ViewerPage library formation-plan and formation-view
# share, and formation-view; included from apps/CMakeLists.txt. three.js comes from Debian's
# libjs-three at page-writing time; the template directory is found beside the installed program or,
# in the build tree, in the sources.
find_path(FORMATION_THREE_DIR three.min.js PATHS /usr/share/javascript/three NO_DEFAULT_PATH
  DOC "Directory of three.min.js (Debian libjs-three)")
if(NOT FORMATION_THREE_DIR)
  set(FORMATION_THREE_DIR /usr/share/javascript/three CACHE PATH "Directory of three.min.js" FORCE)
  message(WARNING "three.js not found (apt-get install libjs-three): formation-plan will not write view.html")
endif()
include(GNUInstallDirs)
set(FORMATION_VIEWER_INSTALL_SUBDIR ${CMAKE_INSTALL_DATADIR}/ompl_formation/viewer CACHE INTERNAL
  "Install directory of the viewer template, relative to the prefix (cmake/FormationInstall.cmake)")

add_library(formation_viewer STATIC
  ${CMAKE_CURRENT_LIST_DIR}/viewer/src/JsonValue.cpp
  ${CMAKE_CURRENT_LIST_DIR}/viewer/src/ViewerPage.cpp)
target_include_directories(formation_viewer PUBLIC ${CMAKE_CURRENT_LIST_DIR})
target_link_libraries(formation_viewer PUBLIC formation_app_support)
target_compile_definitions(formation_viewer PRIVATE
  FORMATION_VIEWER_SOURCE_DIR="${CMAKE_CURRENT_LIST_DIR}/viewer/template"
  FORMATION_VIEWER_INSTALL_SUBDIR="${FORMATION_VIEWER_INSTALL_SUBDIR}"
  FORMATION_THREE_DIR="${FORMATION_THREE_DIR}")
formation_set_warnings(formation_viewer)

add_executable(formation-view ${CMAKE_CURRENT_LIST_DIR}/viewer/formation-view.cpp)
target_link_libraries(formation-view PRIVATE formation_viewer Boost::program_options)
formation_set_warnings(formation-view)
