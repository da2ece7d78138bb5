# projection-solver-benchmark: PolytopeProjection against Ipopt on Potential-Extend's step program.
add_executable(projection-solver-benchmark ${CMAKE_CURRENT_LIST_DIR}/ProjectionSolverBenchmark.cpp)
target_link_libraries(projection-solver-benchmark PRIVATE formation_app_support PkgConfig::IPOPT)
formation_set_warnings(projection-solver-benchmark)
