add_executable(fuzzy_tests test_fll.cpp test_conformance.cpp test_oracle.cpp)
target_link_libraries(fuzzy_tests PRIVATE pfnav::fuzzy GTest::gtest_main)
target_compile_definitions(fuzzy_tests PRIVATE
  PFNAV_FUZZYLITE_EXAMPLES="/usr/share/doc/fuzzylite/examples")
pfnav_warnings(fuzzy_tests)
gtest_discover_tests(fuzzy_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
