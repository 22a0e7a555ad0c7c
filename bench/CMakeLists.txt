file(GLOB BOWC_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)

# A reachability search over the bicycle (docs/MEASUREMENTS.md, intel's start pocket).
add_executable(bowc_bicycle_reach bicycle_reach.cpp)
target_link_libraries(bowc_bicycle_reach PRIVATE bowc_planner)
add_executable(bowc_bench ${BOWC_BENCH_SOURCES})
target_link_libraries(bowc_bench PRIVATE bowc_planner bowc_search bowc_gp benchmark::benchmark benchmark::benchmark_main)
target_compile_definitions(bowc_bench PRIVATE BOWC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The server under load, against a real server process (shares the API tests' client).
add_executable(bowc_server_load server_load.cpp ${PROJECT_SOURCE_DIR}/tests/support/server_process.cpp
  ${PROJECT_SOURCE_DIR}/tests/support/test_paths.cpp)
target_include_directories(bowc_server_load PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(bowc_server_load PRIVATE nlohmann_json::nlohmann_json Threads::Threads)
target_compile_definitions(bowc_server_load PRIVATE BOWC_SOURCE_DIR="${PROJECT_SOURCE_DIR}" BOWC_BINARY_DIR="${PROJECT_BINARY_DIR}")
add_dependencies(bowc_server_load bowconnect-server)

# What watching a run costs the planner (docs/MEASUREMENTS.md, issue 17's target).
add_executable(bowc_watch_cost watch_cost.cpp ${PROJECT_SOURCE_DIR}/tests/support/server_process.cpp
  ${PROJECT_SOURCE_DIR}/tests/support/test_paths.cpp)
target_include_directories(bowc_watch_cost PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(bowc_watch_cost PRIVATE bowc_server_core bowc_planner)
target_compile_definitions(bowc_watch_cost PRIVATE BOWC_SOURCE_DIR="${PROJECT_SOURCE_DIR}" BOWC_BINARY_DIR="${PROJECT_BINARY_DIR}")

# What many clients watching one run cost its planner, against a real server (issue 17).
add_executable(bowc_watchers_cost watchers_cost.cpp ${PROJECT_SOURCE_DIR}/tests/support/server_process.cpp
  ${PROJECT_SOURCE_DIR}/tests/support/test_paths.cpp)
target_include_directories(bowc_watchers_cost PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(bowc_watchers_cost PRIVATE nlohmann_json::nlohmann_json Threads::Threads)
target_compile_definitions(bowc_watchers_cost PRIVATE BOWC_SOURCE_DIR="${PROJECT_SOURCE_DIR}" BOWC_BINARY_DIR="${PROJECT_BINARY_DIR}")
add_dependencies(bowc_watchers_cost bowconnect-server)
