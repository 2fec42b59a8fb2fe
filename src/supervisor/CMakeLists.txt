find_package(yaml-cpp REQUIRED)
find_package(muparser REQUIRED)
# One file per activity (src/activities/), registered in shipped_activities.cpp.
add_library(
  pfnav_supervisor
  src/guards.cpp
  src/mission.cpp
  src/context.cpp
  src/supervisor.cpp
  src/activity_registry.cpp
  src/mission_models.cpp
  src/map_moves.cpp
  src/verification.cpp
  src/activities/walks.cpp
  src/activities/search.cpp
  src/activities/turn_to_goal.cpp
  src/activities/focus.cpp
  src/activities/walk_to_goal.cpp
  src/activities/knock_down.cpp
  src/activities/explore.cpp
  src/activities/change_direction.cpp
  src/activities/shipped_activities.cpp)
pfnav_module(pfnav_supervisor supervisor)
# The supervisor drives a robot_api::RobotPort; it knows nothing of the simulator or the world.
target_link_libraries(pfnav_supervisor PUBLIC pfnav::petri pfnav::navigation pfnav::mapping
                                              pfnav::perception pfnav::robot_api
                                       PRIVATE pfnav::yaml yaml-cpp muparser::muparser)
pfnav_warnings(pfnav_supervisor)
