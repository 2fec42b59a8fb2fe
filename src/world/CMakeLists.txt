find_package(yaml-cpp REQUIRED)
add_library(pfnav_world src/geometry.cpp src/world.cpp src/world_file.cpp src/occupancy_map.cpp
                        src/svg.cpp src/generator.cpp)
add_library(pfnav::world ALIAS pfnav_world)
target_include_directories(pfnav_world PUBLIC include)
target_link_libraries(pfnav_world PUBLIC pfnav::common PRIVATE pfnav::yaml yaml-cpp)
# Shipped worlds are found by name under the source tree's worlds/.
target_compile_definitions(pfnav_world PRIVATE PFNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
pfnav_warnings(pfnav_world)
