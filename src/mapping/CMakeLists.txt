add_library(pfnav_mapping src/occupancy_grid.cpp src/particle_maps.cpp src/planner.cpp src/localizer.cpp
                          src/mapper.cpp)
pfnav_module(pfnav_mapping mapping)
pfnav_warnings(pfnav_mapping)
