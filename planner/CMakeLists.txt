# The planner, one library per layer, each listing the layers it builds on. It knows nothing
# of HTTP.
#
#   util      value types, RNG, errors that name their field     (header-only; Eigen)
#   model     motion models, their capabilities and steering      util
#   world     maps as geometry: distance grids, swept checks      util (+ embree, yaml-cpp, libpng)
#   core      Problem, Trajectory, replay()                       model world
#   gp        Gaussian processes, the acquisition                 util
#   metrics   feasibility and trajectory metrics                  core
#   plan      the planner interface, parameter tables, observers  core metrics (+ nlohmann_json for stats)
#   search    BOW and BOWConnect                                  plan gp
#   baselines the OMPL planners and their benchmark log format; the only layer that sees OMPL    plan
#   planners  the catalog of every planner; plan(); prepare_plan  plan (search, baselines privately)
#   io        JSON in and out: problems, maps, trajectories       core plan (+ nlohmann_json; yaml-cpp for Dynobench's files)
#   render    PNG pictures of maps and trajectories               world (+ libpng)
#   benchmark sweeps, records, tables, plots                      io planners render
#
# A layer's headers are reachable only through its own include root, a folder in the build
# tree holding one link to the layer's sources: a file that includes a layer it does not
# depend on (say search/ including baselines/) fails to compile. Sources are globbed per
# layer, so a new model or map type is one new file.
function(bowc_layer layer)
  cmake_parse_arguments(L "" "" "PUBLIC;PRIVATE" ${ARGN})
  set(root ${CMAKE_BINARY_DIR}/layers/${layer})
  file(MAKE_DIRECTORY ${root})
  file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/${layer} ${root}/${layer} SYMBOLIC)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/*.cpp)
  if(sources)
    add_library(bowc_${layer} STATIC ${sources})
    target_include_directories(bowc_${layer} PUBLIC ${root})
    target_link_libraries(bowc_${layer} PUBLIC ${L_PUBLIC} PRIVATE ${L_PRIVATE})
    set_target_properties(bowc_${layer} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  else()
    add_library(bowc_${layer} INTERFACE)
    target_include_directories(bowc_${layer} INTERFACE ${root})
    target_link_libraries(bowc_${layer} INTERFACE ${L_PUBLIC})
  endif()
endfunction()

bowc_layer(util PUBLIC Eigen3::Eigen)
bowc_layer(model PUBLIC bowc_util)
bowc_layer(world PUBLIC bowc_util PRIVATE yaml-cpp PNG::PNG embree Threads::Threads)
bowc_layer(core PUBLIC bowc_model bowc_world)
bowc_layer(gp PUBLIC bowc_util)
bowc_layer(metrics PUBLIC bowc_core)
bowc_layer(plan PUBLIC bowc_core bowc_metrics nlohmann_json::nlohmann_json)
bowc_layer(search PUBLIC bowc_plan bowc_gp PRIVATE Threads::Threads)
bowc_layer(baselines PUBLIC bowc_plan PRIVATE ${OMPL_LIBRARIES})
target_include_directories(bowc_baselines SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
bowc_layer(planners PUBLIC bowc_plan PRIVATE bowc_search bowc_baselines)
bowc_layer(io PUBLIC bowc_core bowc_plan nlohmann_json::nlohmann_json PRIVATE yaml-cpp)
bowc_layer(render PUBLIC bowc_world PRIVATE PNG::PNG)
bowc_layer(benchmark PUBLIC bowc_io bowc_planners PRIVATE bowc_render)

# The readers of user input, for the fuzz targets (top-level BOWC_FUZZ).
target_compile_options(bowc_io PRIVATE ${BOWC_FUZZ_COVERAGE})
set_source_files_properties(world/mesh_io.cpp world/grey_image.cpp world/pgm_grey.cpp world/png_grey.cpp
  world/occupancy_map.cpp PROPERTIES COMPILE_OPTIONS "${BOWC_FUZZ_COVERAGE}")

# Everything a program that plans needs (the CLI, the server): the catalog, the formats,
# the benchmark (with its OMPL log format) and the pictures.
add_library(bowc_planner INTERFACE)
target_link_libraries(bowc_planner INTERFACE bowc_planners bowc_io bowc_benchmark bowc_render bowc_baselines)

# Benchmark records name the build that made them (commit, build type).
add_custom_target(bowc_build_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${CMAKE_BINARY_DIR}/generated/bowc_build_info.h
          -DBUILD_TYPE=${CMAKE_BUILD_TYPE} -P ${PROJECT_SOURCE_DIR}/cmake/build_info.cmake
  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/bowc_build_info.h
  COMMENT "" VERBATIM)
add_dependencies(bowc_benchmark bowc_build_info)
target_include_directories(bowc_benchmark PRIVATE ${CMAKE_BINARY_DIR}/generated)
