# Catch2 (v2) tests, mirroring the source tree. Each test executable gets one ctest entry.
find_package(Catch2 2 REQUIRED)

add_library(formation_test_main STATIC TestMain.cpp)
target_link_libraries(formation_test_main PUBLIC Catch2::Catch2 ompl_formation::ompl_formation)

# formation_timeout(OUT SECONDS): a test's ctest TIMEOUT, stretched 10-fold in a sanitizer build, where the
# same work takes several times as long (as the time limits inside the tests: tests/common/TestTimeScale.h).
if(FORMATION_SANITIZE)
  set(FORMATION_TIMEOUT_SCALE 10)
else()
  set(FORMATION_TIMEOUT_SCALE 1)
endif()
function(formation_timeout out seconds)
  math(EXPR value "${seconds} * ${FORMATION_TIMEOUT_SCALE}")
  set(${out} ${value} PARENT_SCOPE)
endfunction()

# formation_add_test(NAME src1.cpp [src2.cpp ...]) builds and registers one test program.
function(formation_add_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE formation_test_main)
  target_compile_definitions(${name} PRIVATE
    FORMATION_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FORMATION_BINARY_DIR="${PROJECT_BINARY_DIR}")
  formation_set_warnings(${name})
  add_test(NAME ${name} COMMAND ${name})
endfunction()

add_subdirectory(common)
add_subdirectory(spaces)
add_subdirectory(planners)
add_subdirectory(smoothing)
add_subdirectory(apps)
add_subdirectory(benchmark)
add_subdirectory(ocp)
add_subdirectory(fuzz)
add_subdirectory(cmake_export)
add_subdirectory(viewer)
