# One GoogleTest binary for the whole suite (one link on a 2-core machine); test files
# mirror the planner's layout: tests/model/unicycle_test.cpp tests planner/model/unicycle.*.
file(GLOB_RECURSE BOWC_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
# A build that runs only some of the tests compiles only their files (the TSan build of
# scripts/test-sanitizers: a third of the suite's compile time).
set(BOWC_TEST_FILES "" CACHE STRING "Only these test files (paths under tests/, ;-separated); empty: all")
if(BOWC_TEST_FILES)
  list(TRANSFORM BOWC_TEST_FILES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/ OUTPUT_VARIABLE BOWC_TEST_SOURCES)
endif()
add_executable(bowc_tests ${BOWC_TEST_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/support/test_paths.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/support/server_process.cpp
  ${PROJECT_SOURCE_DIR}/cli/run_pool.cpp)  # the bench's process pool, tested directly
target_include_directories(bowc_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/cli)
# zlib: the hostile-request tests send a gzip bomb.
find_package(ZLIB REQUIRED)
# The tests reach into every layer (search/motion_tree.hpp, baselines/ompl_space.hpp...).
target_link_libraries(bowc_tests PRIVATE bowc_planner bowc_search bowc_baselines bowc_gp bowc_server_core
  GTest::gtest GTest::gtest_main ZLIB::ZLIB fcl)
# The API tests run the real server binary.
add_dependencies(bowc_tests bowconnect-server)
target_compile_definitions(bowc_tests PRIVATE
  BOWC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  BOWC_BINARY_DIR="${PROJECT_BINARY_DIR}")
include(GoogleTest)
gtest_discover_tests(bowc_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

add_subdirectory(fuzz)

# End-to-end checks through the CLI and the independent Python checker.
add_test(NAME cli_end_to_end
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_end_to_end.sh $<TARGET_FILE:bowconnect> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_end_to_end PROPERTIES TIMEOUT 900)
add_test(NAME bench_end_to_end
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/bench_end_to_end.sh $<TARGET_FILE:bowconnect> ${PROJECT_SOURCE_DIR})
set_tests_properties(bench_end_to_end PROPERTIES TIMEOUT 600)

# The README's run command (scripts/run), on this very build folder: only in a Release build,
# the kind scripts/run configures (the sanitizer builds' folders are never handed to it).
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  add_test(NAME studio_run_command
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/ship/run_command_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
  set_tests_properties(studio_run_command PROPERTIES TIMEOUT 600)
endif()

# The README and docs link only into the repository (a clone is all a newcomer has).
find_program(BOWC_PYTHON python3 REQUIRED)
add_test(NAME docs_links COMMAND ${BOWC_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/ship/doc_links_test.py ${PROJECT_SOURCE_DIR})

# The server scaled out (deploy/cluster): Redis, HAProxy and three replicas on loopback, the
# cross-replica scenarios and the faults ten times over. Skipped (77) only when redis-server or
# haproxy is missing; scripts/test installs them.
add_test(NAME cluster_replicas
  COMMAND ${BOWC_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/cluster/cluster_test.py $<TARGET_FILE:bowconnect-server>)
set_tests_properties(cluster_replicas PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77)
# A benchmark sweep as a job array on a private single-node Slurm, against a local run.
add_test(NAME cluster_slurm_sweep
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cluster/slurm_sweep_test.sh $<TARGET_FILE:bowconnect> ${PROJECT_SOURCE_DIR})
set_tests_properties(cluster_slurm_sweep PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77)

# The studio in Debian's chromium through playwright-core (installed by scripts/build).
find_program(BOWC_NODE node REQUIRED)
# Each file starts its own server and browser (tests/web/support/harness.mjs).
function(bowc_browser_test name file)
  add_test(NAME ${name}
    COMMAND ${BOWC_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/web/${file} $<TARGET_FILE:bowconnect-server> ${PROJECT_SOURCE_DIR})
  # Alone, the longest (studio_browser, studio_3d with software WebGL) take about two minutes;
  # beside another test on CI's two cores they have taken 275 s. The timeout is for hangs.
  set_tests_properties(${name} PROPERTIES TIMEOUT 900)
endfunction()
bowc_browser_test(studio_browser studio_test.mjs)
bowc_browser_test(studio_bench_view bench_view_test.mjs)
bowc_browser_test(studio_3d view3d_test.mjs)
bowc_browser_test(studio_map_edit map_edit_test.mjs)
bowc_browser_test(studio_teacher teacher_test.mjs)
# Starts two processes that hog both cores: alone, so that they are the only other load.
# Through HAProxy in front of three replicas sharing runs in Redis; skipped without them.
bowc_browser_test(studio_cluster cluster_studio_test.mjs)
set_tests_properties(studio_cluster PROPERTIES SKIP_RETURN_CODE 77)
bowc_browser_test(studio_busy_machine busy_machine_test.mjs)
set_tests_properties(studio_busy_machine PROPERTIES RUN_SERIAL TRUE TIMEOUT 1500)

# The studio's front-end logic under Node's own test runner. The files are passed one by
# one: Node 18 and 20 treat a directory given to --test differently.
file(GLOB BOWC_WEB_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/web/unit/*.test.mjs)
add_test(NAME web_unit COMMAND ${BOWC_NODE} --test ${BOWC_WEB_UNIT_TESTS})
set_tests_properties(web_unit PROPERTIES TIMEOUT 120)
