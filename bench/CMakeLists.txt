file(GLOB BOWC_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
add_executable(bowc_bench ${BOWC_BENCH_SOURCES})
target_link_libraries(bowc_bench PRIVATE bowc_planner benchmark::benchmark benchmark::benchmark_main)
target_compile_definitions(bowc_bench PRIVATE BOWC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
