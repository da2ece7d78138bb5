formation_add_test(test_formation_plan FormationPlanTest.cpp)
target_compile_definitions(test_formation_plan PRIVATE FORMATION_PLAN="$<TARGET_FILE:formation-plan>")
add_dependencies(test_formation_plan formation-plan)
# The smoothing shared by MPI ranks is checked where the build has MPI and mpirun exists.
find_program(FORMATION_MPIRUN NAMES mpirun mpiexec)
if(FORMATION_MPIRUN AND FORMATION_HAVE_MPI)
  target_compile_definitions(test_formation_plan PRIVATE FORMATION_MPIRUN="${FORMATION_MPIRUN}")
endif()

formation_add_test(test_viewer_page ViewerPageTest.cpp JsonValueTest.cpp)
target_link_libraries(test_viewer_page PRIVATE formation_viewer)
formation_add_test(test_output_directory OutputDirectoryTest.cpp)
target_link_libraries(test_output_directory PRIVATE formation_app_support)
formation_add_test(test_command_line CommandLineTest.cpp)
target_link_libraries(test_command_line PRIVATE formation_app_support)

formation_add_test(test_formation_ocp FormationOcpTest.cpp)
target_compile_definitions(test_formation_ocp PRIVATE FORMATION_OCP="$<TARGET_FILE:formation-ocp>")
add_dependencies(test_formation_ocp formation-ocp)
