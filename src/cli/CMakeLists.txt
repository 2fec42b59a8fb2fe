add_executable(pfnav main.cpp analyze_command.cpp fire_command.cpp check_command.cpp verify_command.cpp fis_command.cpp
                     world_command.cpp calibrate_command.cpp run_command.cpp
                     batch_command.cpp replay_command.cpp robot_command.cpp
                     serve_command.cpp mission_command.cpp net_command.cpp interrupted.cpp
                     written_file.cpp)
target_link_libraries(pfnav PRIVATE pfnav::petri pfnav::fault_handling pfnav::fuzzy pfnav::world pfnav::robot
                                    pfnav::perception pfnav::supervisor pfnav::simulation pfnav::link pfnav::monitor
                                    CLI11::CLI11)
find_package(nlohmann_json REQUIRED)
target_link_libraries(pfnav PRIVATE nlohmann_json::nlohmann_json)
pfnav_warnings(pfnav)
install(TARGETS pfnav EXPORT pfnavTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
