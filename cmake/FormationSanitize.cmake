# Sanitizer and fuzzing builds (issue 18), off by default; `make sanitize` turns the first one on in a
# build directory of its own.
#
# FORMATION_SANITIZE: every target of the project compiled and linked with AddressSanitizer and
#   UndefinedBehaviorSanitizer; UBSan stops at its first report (-fno-sanitize-recover) so that a
#   report fails its test. The suppressions (tests/sanitize/) are set in the tests' environment.
# FORMATION_FUZZ: the libFuzzer programs tests/fuzz/fuzz-* (clang only: -fsanitize=fuzzer); the
#   library is built with -fsanitize=fuzzer-no-link so that the fuzzers see its coverage. Defaults to
#   ON under clang. Without it the harnesses are still built and replayed as tests (g++ included).
option(FORMATION_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  set(formation_fuzz_default ON)
else()
  set(formation_fuzz_default OFF)
endif()
option(FORMATION_FUZZ "Build the libFuzzer harnesses of tests/fuzz (clang)" ${formation_fuzz_default})
if(FORMATION_FUZZ AND NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "FORMATION_FUZZ needs clang's libFuzzer; the harnesses are only replayed")
  set(FORMATION_FUZZ OFF)
endif()

if(FORMATION_SANITIZE)
  # vptr: OMPL and Boost are not instrumented, and their types cross the library boundary.
  # -g1: line tables for the reports, at a fraction of full debug information's build time.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=vptr -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -g1)
  set(FORMATION_SANITIZE_LINK_FLAGS -fsanitize=address,undefined -fno-sanitize=vptr)
  add_link_options(${FORMATION_SANITIZE_LINK_FLAGS})
  string(REPLACE ";" " " FORMATION_SANITIZE_LINK_FLAGS "${FORMATION_SANITIZE_LINK_FLAGS}")
endif()
if(FORMATION_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
