find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
find_package(nlohmann_json REQUIRED)
add_library(pfnav_monitor src/live_mission.cpp src/server.cpp)
add_library(pfnav::monitor ALIAS pfnav_monitor)
target_include_directories(pfnav_monitor PUBLIC include)
target_link_libraries(pfnav_monitor PUBLIC pfnav::supervisor
                                    PRIVATE PkgConfig::HTTPLIB nlohmann_json::nlohmann_json)
pfnav_warnings(pfnav_monitor)
