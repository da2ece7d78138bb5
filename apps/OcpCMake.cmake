# formation-ocp: solves a multi-phase optimal control problem file (issue 6); included from
# apps/CMakeLists.txt. Paths are relative to this file so the snippet works from any include site.
add_executable(formation-ocp ${CMAKE_CURRENT_LIST_DIR}/formation-ocp.cpp)
target_link_libraries(formation-ocp PRIVATE formation_app_support)
formation_set_warnings(formation-ocp)
