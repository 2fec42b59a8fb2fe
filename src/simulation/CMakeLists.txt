find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
add_library(pfnav_simulation src/simulation.cpp src/rc100_channel.cpp src/log_format.cpp
                             src/replay.cpp)
pfnav_module(pfnav_simulation simulation)
target_link_libraries(pfnav_simulation PUBLIC pfnav::supervisor pfnav::robot pfnav::world
                                       PRIVATE pfnav::yaml yaml-cpp nlohmann_json::nlohmann_json)
pfnav_warnings(pfnav_simulation)
