add_library(pfnav_robot_api src/commands.cpp)
pfnav_module(pfnav_robot_api robot_api)
pfnav_warnings(pfnav_robot_api)
