add_executable(world_tests test_world.cpp test_generator.cpp)
target_link_libraries(world_tests PRIVATE pfnav::world GTest::gtest_main)
pfnav_warnings(world_tests)
gtest_discover_tests(world_tests DISCOVERY_TIMEOUT 60 WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
