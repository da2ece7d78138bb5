# ConnectorRRT and its local connectors (seed chapter 3), the planner registry.
formation_add_module(planners
  src/ConnectorRRT.cpp
  src/CountingGoalState.cpp
  src/CountingStateSampler.cpp
  src/DirectConnector.cpp
  src/GramCholesky.cpp
  src/LocalConnector.cpp
  src/ParamRange.cpp
  src/PlannerRegistry.cpp
  src/PolytopeProjection.cpp
  src/PotentialConnector.cpp
  src/RandomConnector.cpp
  src/SparseGramFactor.cpp)
target_link_libraries(ompl_formation_planners PUBLIC ompl_formation::spaces)
# CHOLMOD (SuiteSparse, Debian's libsuitesparse-dev) factorizes SparseGramFactor's base set.
find_path(FORMATION_CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(FORMATION_CHOLMOD_LIBRARY cholmod REQUIRED)
target_include_directories(ompl_formation_planners PRIVATE ${FORMATION_CHOLMOD_INCLUDE_DIR})
target_link_libraries(ompl_formation_planners PRIVATE ${FORMATION_CHOLMOD_LIBRARY})
# CHOLMOD's OpenMP loops (4 threads per large supernode) cost more than they save on its small
# factors; SparseGramFactor turns them off around its calls, through the OpenMP runtime CHOLMOD
# loads (dlsym: no OpenMP flags, so clang's sanitizer build needs no libomp).
target_link_libraries(ompl_formation_planners PRIVATE ${CMAKE_DL_LIBS})
