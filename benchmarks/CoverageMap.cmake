# coverage-map: the region one connector call reaches from the start or the goal of a plane problem
# (seed section 3.3.1, Figs. 3.10-3.13), as CSV for scripts/write_results.py.
add_executable(coverage-map ${CMAKE_CURRENT_LIST_DIR}/CoverageMapMain.cpp ${CMAKE_CURRENT_LIST_DIR}/CoverageMap.cpp)
target_link_libraries(coverage-map PRIVATE formation_app_support)
formation_set_warnings(coverage-map)
