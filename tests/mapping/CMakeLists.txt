add_executable(mapping_tests test_mapping.cpp)
target_link_libraries(mapping_tests PRIVATE pfnav::mapping GTest::gtest_main)
pfnav_warnings(mapping_tests)
gtest_discover_tests(mapping_tests DISCOVERY_TIMEOUT 60)
