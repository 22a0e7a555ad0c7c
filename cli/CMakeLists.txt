file(GLOB BOWC_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(bowconnect ${BOWC_CLI_SOURCES})
target_link_libraries(bowconnect PRIVATE bowc_planner)
