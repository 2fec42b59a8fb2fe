add_executable(supervisor_tests test_supervisor.cpp test_map_navigation.cpp test_paper_mission.cpp
                                test_verification.cpp test_activity_registry.cpp
                                test_mission_base.cpp test_batch.cpp test_pinned_outcomes.cpp)
find_package(nlohmann_json REQUIRED)
find_package(yaml-cpp REQUIRED)
target_link_libraries(supervisor_tests PRIVATE pfnav::simulation pfnav::world GTest::gtest_main
                                               nlohmann_json::nlohmann_json yaml-cpp)
# The map navigator's moves are tested from their private header.
target_include_directories(supervisor_tests PRIVATE ${PROJECT_SOURCE_DIR}/src/supervisor/src
                                                    ${PROJECT_SOURCE_DIR}/src/simulation/src
                                                    ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(supervisor_tests PRIVATE PFNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
pfnav_warnings(supervisor_tests)
gtest_discover_tests(supervisor_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
