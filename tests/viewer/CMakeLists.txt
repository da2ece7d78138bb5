# The viewer in a real browser (issue 17): Debian's chromium driven by playwright-core under Node.js.
# viewer_npm_ci installs the pinned playwright-core (package-lock.json) into the build tree as a ctest
# fixture, so a fresh machine needs only the npm registry; the browser is never downloaded.
find_program(FORMATION_NODE node)
find_program(FORMATION_NPM npm)
find_program(FORMATION_CHROMIUM chromium)
set(viewer_dir ${CMAKE_CURRENT_BINARY_DIR})
configure_file(package.json ${viewer_dir}/package.json COPYONLY)
configure_file(package-lock.json ${viewer_dir}/package-lock.json COPYONLY)
if(FORMATION_NODE AND FORMATION_NPM AND FORMATION_CHROMIUM)
  formation_timeout(_timeout_300 300)
  add_test(NAME viewer_npm_ci COMMAND ${FORMATION_NPM} ci --no-audit --no-fund --loglevel=error
    WORKING_DIRECTORY ${viewer_dir})
  set_tests_properties(viewer_npm_ci PROPERTIES FIXTURES_SETUP viewer_node_modules TIMEOUT ${_timeout_300})
  add_test(NAME test_viewer_browser COMMAND ${FORMATION_NODE} --test-reporter=spec
    ${CMAKE_CURRENT_SOURCE_DIR}/ViewerBrowserTest.mjs)
  set_tests_properties(test_viewer_browser PROPERTIES FIXTURES_REQUIRED viewer_node_modules TIMEOUT ${_timeout_300}
    ENVIRONMENT "VIEWER_NODE_MODULES=${viewer_dir}/node_modules;VIEWER_WORK_DIR=${viewer_dir}/output;\
FORMATION_PLAN=$<TARGET_FILE:formation-plan>;FORMATION_VIEW=$<TARGET_FILE:formation-view>;\
FORMATION_SOURCE_DIR=${PROJECT_SOURCE_DIR};CHROMIUM=${FORMATION_CHROMIUM}")
else()
  # Fails rather than skips: the browser test is part of the suite (make test installs chromium).
  add_test(NAME test_viewer_browser COMMAND sh -c
    "echo 'test_viewer_browser needs node, npm and chromium (apt-get install nodejs chromium)' >&2; exit 1")
endif()
