find_package(yaml-cpp REQUIRED)
find_package(muparser REQUIRED)
add_library(pfnav_supervisor src/guards.cpp src/mission.cpp src/context.cpp src/activities.cpp
                             src/supervisor.cpp src/activity_registry.cpp src/mission_models.cpp
                             src/map_moves.cpp src/verification.cpp)
pfnav_module(pfnav_supervisor supervisor)
# The supervisor drives a robot_api::RobotPort; it knows nothing of the simulator or the world.
target_link_libraries(pfnav_supervisor PUBLIC pfnav::petri pfnav::navigation pfnav::mapping
                                              pfnav::perception pfnav::robot_api
                                       PRIVATE pfnav::yaml yaml-cpp muparser::muparser)
pfnav_warnings(pfnav_supervisor)
