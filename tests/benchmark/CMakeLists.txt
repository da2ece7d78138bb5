# formation-benchmark (issue 5): config parsing (Catch2), and app-level campaigns checked through
# Debian's ompl_benchmark_statistics (CheckCampaign.py): a smoke run, an interrupted run, bad
# parameters, saved paths and, if the build has MPI and mpirun exists, a 2-rank against a 1-rank campaign.
# The results page generator on a tiny database (CheckResults.py) and coverage-map on a tiny grid
# (CheckCoverageMap.py).
formation_add_test(test_benchmark_config BenchmarkConfigTest.cpp)
target_link_libraries(test_benchmark_config PRIVATE formation_benchmark_support)

find_program(FORMATION_MPIRUN NAMES mpirun mpiexec)
formation_timeout(_timeout_60 60)
formation_timeout(_timeout_120 120)
formation_timeout(_timeout_300 300)
set(_check /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/CheckCampaign.py
    --app $<TARGET_FILE:formation-benchmark> --source ${PROJECT_SOURCE_DIR}
    --work ${CMAKE_CURRENT_BINARY_DIR})
foreach(_case smoke interrupt badparam savepaths omplapp hostile)
  add_test(NAME test_benchmark_${_case} COMMAND ${_check} ${_case})
  set_tests_properties(test_benchmark_${_case} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT ${_timeout_60})
endforeach()
# Planner Arena's R app driven headless (CheckPlannerArena.R) on two merged logs; skipped without R.
set(FORMATION_PLANNERARENA_DIR /usr/share/ompl/plannerarena CACHE PATH "Planner Arena's R app (ompl-plannerarena)")
add_test(NAME test_planner_arena COMMAND ${_check} --plannerarena ${FORMATION_PLANNERARENA_DIR} plannerarena)
set_tests_properties(test_planner_arena PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT ${_timeout_300})
if(FORMATION_MPIRUN)
  add_test(NAME test_benchmark_mpi COMMAND ${_check} --mpirun ${FORMATION_MPIRUN} mpi)
  set_tests_properties(test_benchmark_mpi PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT ${_timeout_60})
endif()

add_test(NAME test_results_script COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/CheckResults.py
         --source ${PROJECT_SOURCE_DIR} --work ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(test_results_script PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT ${_timeout_120})
add_test(NAME test_coverage_map COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/CheckCoverageMap.py
         --app $<TARGET_FILE:coverage-map> --source ${PROJECT_SOURCE_DIR} --work ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(test_coverage_map PROPERTIES TIMEOUT ${_timeout_60})
