add_library(pfnav_mapping src/occupancy_grid.cpp src/particle_maps.cpp src/planner.cpp src/localizer.cpp
                          src/mapper.cpp)
add_library(pfnav::mapping ALIAS pfnav_mapping)
target_include_directories(pfnav_mapping PUBLIC include)
pfnav_warnings(pfnav_mapping)
