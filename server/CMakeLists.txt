# The planning server. Two libraries because of one constraint: websocketpp 0.8 does not
# compile as C++20, so the WebSocket half (stream_server.cpp) is its own C++17 target behind a
# header that uses nothing newer; everything else is C++20 like the rest of the project.
find_package(PkgConfig REQUIRED)
# Debian's cpp-httplib is a compiled library with only a pkg-config file; its flags carry the
# OpenSSL / zlib / Brotli macros the library was built with, which our code must match.
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
# hiredis: Redis, for replicas that share runs (--redis, run_cluster.hpp).
pkg_check_modules(HIREDIS REQUIRED IMPORTED_TARGET hiredis)
find_path(WEBSOCKETPP_INCLUDE_DIR websocketpp/server.hpp REQUIRED)
find_path(ASIO_INCLUDE_DIR asio.hpp REQUIRED)

add_library(bowc_stream STATIC stream_server.cpp)
set_target_properties(bowc_stream PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON POSITION_INDEPENDENT_CODE ON)
target_include_directories(bowc_stream SYSTEM PRIVATE ${WEBSOCKETPP_INCLUDE_DIR} ${ASIO_INCLUDE_DIR})
target_include_directories(bowc_stream PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(bowc_stream PRIVATE ASIO_STANDALONE)
target_link_libraries(bowc_stream PUBLIC Threads::Threads)

# The OpenAPI description is compiled in, so the binary serves exactly the file in the tree.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/openapi.json BOWC_OPENAPI_TEXT)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/openapi_text.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/openapi_text.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/openapi.json)

add_library(bowc_server_core STATIC
  api_error.cpp api_server.cpp http_lobby.cpp isolated_plan.cpp map_library.cpp plan_request.cpp planner_process.cpp run_recorder.cpp
  redis_client.cpp run_cluster.cpp run_registry.cpp server_config.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/openapi_text.cpp)
target_include_directories(bowc_server_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bowc_server_core PUBLIC bowc_planner bowc_stream PkgConfig::HTTPLIB PkgConfig::HIREDIS)

set_source_files_properties(plan_request.cpp map_library.cpp PROPERTIES COMPILE_OPTIONS "${BOWC_FUZZ_COVERAGE}")

add_executable(bowconnect-server main.cpp)
target_link_libraries(bowconnect-server PRIVATE bowc_server_core)
