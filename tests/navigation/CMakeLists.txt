add_executable(navigation_tests test_wall_follower_navigator.cpp test_obstacle_memory.cpp
                                test_beam_edges.cpp)
target_link_libraries(navigation_tests PRIVATE pfnav::navigation GTest::gtest_main)
target_compile_definitions(navigation_tests PRIVATE PFNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
pfnav_warnings(navigation_tests)
gtest_discover_tests(navigation_tests DISCOVERY_TIMEOUT 60)
