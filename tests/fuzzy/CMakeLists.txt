add_executable(fuzzy_tests test_fll.cpp test_conformance.cpp test_oracle.cpp test_wall_follower.cpp
                           test_compiled.cpp test_formats.cpp test_random_engines.cpp test_surface.cpp
                           ${PROJECT_SOURCE_DIR}/tests/support/random_fis.cpp)
target_link_libraries(fuzzy_tests PRIVATE pfnav::fuzzy GTest::gtest_main)
target_include_directories(fuzzy_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(fuzzy_tests PRIVATE PFNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
pfnav_warnings(fuzzy_tests)
gtest_discover_tests(fuzzy_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
