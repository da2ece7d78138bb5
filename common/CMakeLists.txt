# What several modules share: the located file error, YAML reading, result-file writing, the Ipopt
# session set-up. Depends on nothing of the project; Eigen publicly (JsonWriter writes vectors),
# yaml-cpp and Ipopt privately.
formation_add_module(common
  src/AtomicFile.cpp
  src/InputFile.cpp
  src/IpoptSession.cpp
  src/JsonWriter.cpp
  src/ScenarioError.cpp
  src/Utf8.cpp
  src/YamlReader.cpp)
target_link_libraries(ompl_formation_common
  PUBLIC Eigen3::Eigen
  PRIVATE yaml-cpp PkgConfig::IPOPT)
formation_use_common_private(ompl_formation_common)
