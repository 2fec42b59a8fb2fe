add_executable(yaml_tests test_document.cpp test_text.cpp)
target_link_libraries(yaml_tests PRIVATE pfnav::yaml GTest::gtest_main)
pfnav_warnings(yaml_tests)
gtest_discover_tests(yaml_tests DISCOVERY_TIMEOUT 60)
