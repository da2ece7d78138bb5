# Benchmarks (not tests: they measure time). Each snippet adds one executable.
include(${CMAKE_CURRENT_SOURCE_DIR}/SmootherBenchmark.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/ProjectionSolverBenchmark.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/QpSolverBenchmark.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/CoverageMap.cmake)
