# formation-benchmark: benchmark configs through OMPL's Benchmark harness (issue 5). MPI is optional:
# without it the runs are still split by the launcher's rank variables (see CampaignRanks.h).
add_library(formation_benchmark_support STATIC
  ${CMAKE_CURRENT_LIST_DIR}/benchmark/src/BenchmarkConfig.cpp
  ${CMAKE_CURRENT_LIST_DIR}/benchmark/src/CampaignBenchmark.cpp
  ${CMAKE_CURRENT_LIST_DIR}/benchmark/src/CampaignRanks.cpp
  ${CMAKE_CURRENT_LIST_DIR}/benchmark/src/SolutionPathSaver.cpp)
target_include_directories(formation_benchmark_support PUBLIC ${CMAKE_CURRENT_LIST_DIR})
target_link_libraries(formation_benchmark_support PUBLIC ompl_formation::ompl_formation PRIVATE formation_app_support)
if(MPI_CXX_FOUND)  # found by apps/CMakeLists.txt
  target_compile_definitions(formation_benchmark_support PRIVATE FORMATION_WITH_MPI)
  target_link_libraries(formation_benchmark_support PRIVATE MPI::MPI_CXX)
endif()
formation_set_warnings(formation_benchmark_support)

add_executable(formation-benchmark ${CMAKE_CURRENT_LIST_DIR}/formation-benchmark.cpp)
target_link_libraries(formation-benchmark PRIVATE formation_benchmark_support formation_app_support
                      Boost::program_options)
formation_set_warnings(formation-benchmark)
