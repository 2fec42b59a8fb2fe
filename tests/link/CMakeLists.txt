add_executable(link_tests test_protocol.cpp test_transport.cpp test_linked_mission.cpp
                          test_link_sessions.cpp test_body_bus.cpp)
# libsodium: the test oracle of the firmware's SipHash-2-4 (pfnav itself does not link it).
find_package(PkgConfig REQUIRED)
pkg_check_modules(SODIUM REQUIRED IMPORTED_TARGET libsodium)
target_link_libraries(link_tests PRIVATE pfnav::link pfnav::simulation GTest::gtest_main util PkgConfig::SODIUM)
target_compile_definitions(link_tests PRIVATE PFNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
pfnav_warnings(link_tests)
gtest_discover_tests(link_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
