find_package(yaml-cpp REQUIRED)
add_library(pfnav_world src/geometry.cpp src/world.cpp src/world_file.cpp src/occupancy_map.cpp
                        src/svg.cpp src/generator.cpp)
pfnav_module(pfnav_world world)
target_link_libraries(pfnav_world PUBLIC pfnav::common PRIVATE pfnav::yaml yaml-cpp)
pfnav_warnings(pfnav_world)
