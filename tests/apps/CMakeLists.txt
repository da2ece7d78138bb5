formation_add_test(test_formation_plan FormationPlanTest.cpp)
target_compile_definitions(test_formation_plan PRIVATE FORMATION_PLAN="$<TARGET_FILE:formation-plan>")
add_dependencies(test_formation_plan formation-plan)

formation_add_test(test_viewer_page ViewerPageTest.cpp JsonValueTest.cpp)
target_link_libraries(test_viewer_page PRIVATE formation_viewer)
