# Run by ctest as a script: install the project to a scratch prefix, build the consumer against the
# install and run it (consumer: a scenario file with RRTConnect; api_example: docs/api.md; ompl_user:
# ConnectorRRT as an OMPL user meets it), then run the installed programs from the prefix: formation-plan
# on an installed scenario, formation-benchmark on a config in OMPL.app's style (its log converted
# with ompl_benchmark_statistics when Debian's ompl-demos is there), formation-ocp and the plotting
# scripts.
file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)

function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
  set(err "${err}" PARENT_SCOPE)
endfunction()

run("install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
# The project's compiler and, under make sanitize, its sanitizer link flags.
run("configuring the consumer" ${CMAKE_COMMAND} -S ${CONSUMER_SOURCE} -B ${WORK_DIR}/build
  -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=${CXX}
  "-DCMAKE_EXE_LINKER_FLAGS=${LINK_FLAGS}")
run("building the consumer" ${CMAKE_COMMAND} --build ${WORK_DIR}/build)

run("consumer" ${WORK_DIR}/build/consumer ${SCENARIO})
if(NOT out MATCHES "solved 1")
  message(FATAL_ERROR "the consumer did not solve: ${out}")
endif()
foreach(program api_example ompl_user)
  run(${program} ${WORK_DIR}/build/${program})
  message(STATUS "${program}: ${out}")
endforeach()

# The installed programs, from the prefix alone.
set(scenarios ${prefix}/share/ompl_formation/scenarios)
run("installed formation-plan" ${prefix}/bin/formation-plan ${scenarios}/simple_maneuver.yaml --planner RRTConnect
  --out ${WORK_DIR}/plan --quiet)
if(NOT EXISTS ${WORK_DIR}/plan/summary.json)
  message(FATAL_ERROR "formation-plan wrote no summary.json")
endif()
file(WRITE ${WORK_DIR}/campaign/omplapp.cfg "# OMPL.app's style: inline comments, a renamed instance, output directory
[problem]
name=installed                   # experiment name
scenario=${scenarios}/narrow_passage_2d.yaml
[benchmark]
time_limit=0.5                   # s per run
mem_limit=1000.0
run_count=2
output=logs                      # a directory, next to this file
[planner]
RRTConnect=
rrtconnect=
rrtconnect.range=0.05
rrtconnect.name=short
connectorrrt=
")
run("installed formation-benchmark" ${prefix}/bin/formation-benchmark ${WORK_DIR}/campaign/omplapp.cfg --quiet)
set(log ${WORK_DIR}/campaign/logs/installed.log)
if(NOT EXISTS ${log})
  message(FATAL_ERROR "formation-benchmark wrote no ${log}")
endif()
find_program(STATISTICS ompl_benchmark_statistics)
if(STATISTICS)
  run("ompl_benchmark_statistics" /usr/bin/python3 ${STATISTICS} ${log} -d ${WORK_DIR}/campaign/installed.db)
endif()
run("installed formation-ocp" ${prefix}/bin/formation-ocp --help)
foreach(script formation-plot-trajectory formation-plot-ocp)
  run("installed ${script}" ${prefix}/bin/${script} --help)
endforeach()
message(STATUS "installed programs ran from ${prefix}/bin")

# The installed programs find the installed viewer template (share/ompl_formation/viewer) and write
# view.html beside a result.
run("installed formation-view" ${prefix}/bin/formation-view --help)
string(REGEX REPLACE "[ \n]+" "" flat "${out}")  # the help wraps long defaults
if(NOT flat MATCHES "${prefix}/share/ompl_formation/viewer")
  message(FATAL_ERROR "the installed formation-view does not use the installed template:\n${out}")
endif()
run("installed formation-plan --smoother none" ${prefix}/bin/formation-plan ${SCENARIO} --smoother none --quiet
  --out ${WORK_DIR}/result)
if(NOT EXISTS ${WORK_DIR}/result/view.html)
  message(FATAL_ERROR "the installed formation-plan wrote no view.html")
endif()
