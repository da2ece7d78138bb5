# The loaders' fuzz harnesses (issue 18). Each one is replayed over its corpus (tests/fuzz/corpus/NAME:
# seeds and every reproducer of a defect found, named after it) and the shipped files of its kind, as
# an ordinary test of every build; under clang (FORMATION_FUZZ) each is also a libFuzzer program
# fuzz-NAME, run as docs/architecture.md ("Build and CI") says.
set(fuzz_corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus)

# formation_add_fuzzer(NAME HARNESS.cpp LIBRARY RUNS INPUTS...): RUNS inputs in the short libFuzzer test.
function(formation_add_fuzzer name harness library runs)
  add_executable(fuzz-replay-${name} ${harness} FuzzReplay.cpp)
  target_link_libraries(fuzz-replay-${name} PRIVATE ${library})
  formation_set_warnings(fuzz-replay-${name})
  add_test(NAME fuzz_replay_${name} COMMAND fuzz-replay-${name} ${ARGN})
  if(FORMATION_FUZZ)
    add_executable(fuzz-${name} ${harness})
    target_link_libraries(fuzz-${name} PRIVATE ${library})
    target_compile_options(fuzz-${name} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz-${name} PRIVATE -fsanitize=fuzzer)
    formation_set_warnings(fuzz-${name})
    # A short deterministic run from the corpus: the harness links and runs under libFuzzer. New inputs
    # go to the first directory, in the build tree, never into the sources.
    file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/new_${name})
    add_test(NAME fuzz_run_${name}
             COMMAND fuzz-${name} -runs=${runs} -seed=1 -max_len=4096 ${CMAKE_CURRENT_BINARY_DIR}/new_${name}
                     ${fuzz_corpus}/${name})
  endif()
endfunction()

formation_add_fuzzer(scenario ScenarioFuzzer.cpp ompl_formation::ompl_formation 3000
                     ${fuzz_corpus}/scenario ${PROJECT_SOURCE_DIR}/scenarios)
# Fewer for ocp: an input can build phases of up to 10000 nodes and an Ipopt instance per option.
formation_add_fuzzer(ocp OcpFuzzer.cpp ompl_formation::ompl_formation 300
                     ${fuzz_corpus}/ocp ${PROJECT_SOURCE_DIR}/scenarios/ocp)
formation_add_fuzzer(benchmark_config BenchmarkConfigFuzzer.cpp formation_benchmark_support 3000
                     ${fuzz_corpus}/benchmark_config ${PROJECT_SOURCE_DIR}/benchmarks/configs)
