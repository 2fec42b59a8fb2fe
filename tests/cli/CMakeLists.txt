# The pfnav command as a user runs it (output, the JSON contract, exit codes, diagnostics).
find_package(nlohmann_json REQUIRED)
add_executable(cli_tests test_cli.cpp)
target_link_libraries(cli_tests PRIVATE pfnav::petri GTest::gtest_main nlohmann_json::nlohmann_json)
target_include_directories(cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(cli_tests PRIVATE PFNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             PFNAV_BINARY="$<TARGET_FILE:pfnav>")
add_dependencies(cli_tests pfnav)
pfnav_warnings(cli_tests)
gtest_discover_tests(cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
