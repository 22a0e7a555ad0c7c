file(GLOB BOWC_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)

# A reachability search over the bicycle (docs/MEASUREMENTS.md, intel's start pocket).
add_executable(bowc_bicycle_reach bicycle_reach.cpp)
target_link_libraries(bowc_bicycle_reach PRIVATE bowc_planner)
add_executable(bowc_bench ${BOWC_BENCH_SOURCES})
target_link_libraries(bowc_bench PRIVATE bowc_planner bowc_search bowc_gp benchmark::benchmark benchmark::benchmark_main)
target_compile_definitions(bowc_bench PRIVATE BOWC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Benches that run the real server or its recorder (they share the API tests' client).
function(bowc_server_bench name source)
  add_executable(${name} ${source} ${PROJECT_SOURCE_DIR}/tests/support/server_process.cpp
    ${PROJECT_SOURCE_DIR}/tests/support/test_paths.cpp)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests ${PROJECT_SOURCE_DIR}/server)
  target_link_libraries(${name} PRIVATE nlohmann_json::nlohmann_json Threads::Threads)
  target_compile_definitions(${name} PRIVATE BOWC_SOURCE_DIR="${PROJECT_SOURCE_DIR}" BOWC_BINARY_DIR="${PROJECT_BINARY_DIR}")
  add_dependencies(${name} bowconnect-server)
endfunction()
# The server under load: throughput, latency, stream clients, slow clients.
bowc_server_bench(bowc_server_load server_load.cpp)
# Mixed load for minutes with the server's memory sampled (issue 19).
bowc_server_bench(bowc_server_soak server_soak.cpp)
# What watching a run costs the planner, in process (docs/MEASUREMENTS.md, issue 17).
bowc_server_bench(bowc_watch_cost watch_cost.cpp)
target_link_libraries(bowc_watch_cost PRIVATE bowc_server_core bowc_planner)
# What many clients watching one run cost its planner, against a real server (issue 17).
bowc_server_bench(bowc_watchers_cost watchers_cost.cpp)
