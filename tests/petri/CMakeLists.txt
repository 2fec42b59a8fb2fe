add_executable(petri_tests test_net.cpp test_pnml.cpp test_invariants.cpp test_state_space.cpp
                           test_paper_net.cpp test_mcc.cpp test_queries.cpp test_temporal.cpp
                           test_parallel_exploration.cpp)
target_link_libraries(petri_tests PRIVATE pfnav::petri GTest::gtest_main nlohmann_json::nlohmann_json)
target_include_directories(petri_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(petri_tests PRIVATE PFNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
pfnav_warnings(petri_tests)
gtest_discover_tests(petri_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
