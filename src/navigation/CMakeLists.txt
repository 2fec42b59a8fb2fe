add_library(pfnav_navigation src/wall_follower.cpp src/obstacle_memory.cpp src/beam_edges.cpp)
pfnav_module(pfnav_navigation navigation)
target_link_libraries(pfnav_navigation PUBLIC pfnav::fuzzy)
pfnav_warnings(pfnav_navigation)
