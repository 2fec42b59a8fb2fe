add_executable(common_tests test_data_path.cpp)
target_link_libraries(common_tests PRIVATE pfnav::common GTest::gtest_main)
pfnav_warnings(common_tests)
gtest_discover_tests(common_tests DISCOVERY_TIMEOUT 60)
