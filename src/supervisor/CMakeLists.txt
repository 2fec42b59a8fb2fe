find_package(yaml-cpp REQUIRED)
find_package(muparser REQUIRED)
find_package(nlohmann_json REQUIRED)
add_library(pfnav_supervisor src/guards.cpp src/mission.cpp src/context.cpp src/activities.cpp
                             src/supervisor.cpp src/activity_registry.cpp src/simulation.cpp src/rc100_channel.cpp src/log_format.cpp src/replay.cpp
                             src/mission_models.cpp src/map_moves.cpp src/verification.cpp)
pfnav_module(pfnav_supervisor supervisor)
target_link_libraries(pfnav_supervisor PUBLIC pfnav::petri pfnav::navigation pfnav::mapping pfnav::perception
                                              pfnav::robot
                                       PRIVATE pfnav::yaml yaml-cpp muparser::muparser nlohmann_json::nlohmann_json)
pfnav_warnings(pfnav_supervisor)
