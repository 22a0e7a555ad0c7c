# `cmake -S . -B build --graphviz=targets.dot` draws our own targets and how they depend on
# each other (docs/architecture/README.md): of the system libraries only OMPL, to show which
# layer links it.
set(GRAPHVIZ_GENERATE_PER_TARGET FALSE)
set(GRAPHVIZ_GENERATE_DEPENDERS FALSE)
set(GRAPHVIZ_IGNORE_TARGETS
    "^Eigen" "^Threads" "^nlohmann" "^GTest" "^benchmark::" "^ZLIB" "^PNG" "^yaml-cpp$" "^embree$" "boost"
    "^ode$" "^PkgConfig" "httplib" "^bowc_server_load$" "^bowc_bench$")
