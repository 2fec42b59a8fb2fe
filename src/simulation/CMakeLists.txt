find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
add_library(pfnav_simulation src/simulation.cpp src/rc100_channel.cpp src/log_format.cpp
                             src/replay.cpp src/batch.cpp src/linked_run.cpp)
pfnav_module(pfnav_simulation simulation)
find_package(Threads REQUIRED)
target_link_libraries(pfnav_simulation PUBLIC pfnav::supervisor pfnav::robot pfnav::world pfnav::link
                                              nlohmann_json::nlohmann_json
                                       PRIVATE pfnav::yaml yaml-cpp Threads::Threads)
pfnav_warnings(pfnav_simulation)
