# The planner library: models, worlds, formats, metrics, search. It knows nothing of HTTP.
# Sources are globbed so that a new motion model or map type is one new file.
file(GLOB_RECURSE BOWC_PLANNER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(bowc_planner STATIC ${BOWC_PLANNER_SOURCES})
target_include_directories(bowc_planner PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(bowc_planner SYSTEM PUBLIC ${OMPL_INCLUDE_DIRS})
target_link_libraries(bowc_planner
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE yaml-cpp PNG::PNG embree ${OMPL_LIBRARIES})
set_target_properties(bowc_planner PROPERTIES POSITION_INDEPENDENT_CODE ON)
