# qp-solver-benchmark: InteriorPointQp on the stage-structured L1-fuel double integrator, K = 25 .. 800.
add_executable(qp-solver-benchmark ${CMAKE_CURRENT_LIST_DIR}/QpSolverBenchmark.cpp)
target_link_libraries(qp-solver-benchmark PRIVATE ompl_formation::smoothing formation_app_support)
formation_set_warnings(qp-solver-benchmark)
