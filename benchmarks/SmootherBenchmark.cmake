# Smoother benchmark (issue 4, docs/smoothing.md "Measurements"); included by benchmarks/CMakeLists.txt.
add_executable(smoother-benchmark ${CMAKE_CURRENT_LIST_DIR}/SmootherBenchmark.cpp)
target_link_libraries(smoother-benchmark PRIVATE formation_app_support)
formation_set_warnings(smoother-benchmark)
