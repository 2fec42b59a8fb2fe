add_executable(pfnav main.cpp analyze_command.cpp fire_command.cpp)
target_link_libraries(pfnav PRIVATE pfnav::petri CLI11::CLI11)
pfnav_warnings(pfnav)
