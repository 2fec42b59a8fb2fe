add_library(pfnav_petri
  src/net.cpp src/firing.cpp src/pnml_reader.cpp src/pnml_writer.cpp src/dot_writer.cpp
  src/invariants.cpp src/structure.cpp src/marking_codec.cpp src/state_store.cpp src/page_buffer.cpp
  src/state_space.cpp src/exploration_run.cpp src/expander.cpp src/sequential_explorer.cpp
  src/parallel_explorer.cpp src/transition_program.cpp src/liveness.cpp src/coverability.cpp src/analysis.cpp src/report.cpp
  src/query.cpp src/mcc_queries.cpp src/temporal_formula.cpp src/temporal_graph.cpp src/ctl_checker.cpp
  src/ltl_checker.cpp src/text_query.cpp)
pfnav_module(pfnav_petri petri)
find_package(Threads REQUIRED)
target_link_libraries(pfnav_petri PUBLIC pfnav::common PRIVATE Threads::Threads pugixml::pugixml nlohmann_json::nlohmann_json)
pfnav_warnings(pfnav_petri)
