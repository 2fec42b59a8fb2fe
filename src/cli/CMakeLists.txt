add_executable(pfnav main.cpp analyze_command.cpp fire_command.cpp fis_command.cpp)
target_link_libraries(pfnav PRIVATE pfnav::petri pfnav::fuzzy CLI11::CLI11)
pfnav_warnings(pfnav)
