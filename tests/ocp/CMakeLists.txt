# Multi-phase optimal control (issue 6).
formation_add_test(test_ocp_transcription TestTranscription.cpp)
formation_add_test(test_ocp_analytic TestAnalytic.cpp)
formation_add_test(test_ocp_seed_problems TestSeedProblems.cpp)
formation_add_test(test_ocp_bound TestMinimumTimeBound.cpp)
formation_add_test(test_ocp_multi_start TestMultiStart.cpp)
formation_add_test(test_ocp_scenario_loader OcpScenarioLoaderTest.cpp)

# The app: a solved seed problem writes the documented files; a bad file exits 2 and writes nothing;
# --starts/--seed reach summary.json (fields: name; file; exit code; starts, seed or -).
if(TARGET formation-ocp)
  foreach(case "uav_obstacles_ntg;${PROJECT_SOURCE_DIR}/scenarios/ocp/uav_obstacles_ntg.yaml;0;-;-"
                "bad_file;${CMAKE_CURRENT_SOURCE_DIR}/data/bad_nodes.yaml;2;-;-"
                "multi_start;${PROJECT_SOURCE_DIR}/scenarios/ocp/sensor.yaml;0;2;3")
    list(GET case 0 name)
    list(GET case 1 file)
    list(GET case 2 expect)
    list(GET case 3 starts)
    list(GET case 4 seed)
    add_test(NAME ocp_app_${name}
             COMMAND ${CMAKE_COMMAND} -DAPP=$<TARGET_FILE:formation-ocp> -DFILE=${file}
                     -DOUT=${CMAKE_CURRENT_BINARY_DIR}/app_${name} -DEXPECT=${expect} -DSTARTS=${starts}
                     -DSEED=${seed} -P ${CMAKE_CURRENT_SOURCE_DIR}/RunApp.cmake)
  endforeach()
endif()

# Plots only when Debian's matplotlib is importable (optional, seed Figs. 4.4-4.11, A.1-A.2).
# Debian's python3-matplotlib (cmake/install-deps.sh) belongs to /usr/bin/python3, not to a python3
# earlier on PATH.
if(EXISTS /usr/bin/python3 AND NOT DEFINED Python3_EXECUTABLE)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND AND TARGET formation-ocp)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import matplotlib" RESULT_VARIABLE no_matplotlib
                  OUTPUT_QUIET ERROR_QUIET)
  if(no_matplotlib EQUAL 0)
    add_test(NAME ocp_plot
             COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/plot_ocp.py
                     ${CMAKE_CURRENT_BINARY_DIR}/app_uav_obstacles_ntg --out ${CMAKE_CURRENT_BINARY_DIR}/plots)
    set_tests_properties(ocp_plot PROPERTIES DEPENDS ocp_app_uav_obstacles_ntg)
  endif()
endif()
