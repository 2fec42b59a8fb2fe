find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
find_package(nlohmann_json REQUIRED)
add_executable(monitor_tests test_server.cpp test_protections.cpp)
target_link_libraries(monitor_tests PRIVATE pfnav::monitor pfnav::link PkgConfig::HTTPLIB
                                            nlohmann_json::nlohmann_json GTest::gtest_main)
pfnav_warnings(monitor_tests)
gtest_discover_tests(monitor_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)
target_compile_definitions(monitor_tests PRIVATE PFNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
