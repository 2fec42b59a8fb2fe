# Its own executable: it replaces the global operator new to count allocations.
add_executable(realtime_tests test_no_allocation.cpp)
target_link_libraries(realtime_tests PRIVATE pfnav::simulation GTest::gtest_main)
target_compile_definitions(realtime_tests PRIVATE PFNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
pfnav_warnings(realtime_tests)
gtest_discover_tests(realtime_tests DISCOVERY_TIMEOUT 60)
