# Mutants of every file pfnav reads, through the real command (issue 15): no signal, no hang
# (10 s), no internal error; every refusal exit 2 with file:line:col.
add_executable(mutation_tests test_mutants.cpp)
target_link_libraries(mutation_tests PRIVATE GTest::gtest_main)
target_compile_definitions(mutation_tests PRIVATE PFNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                  PFNAV_BINARY="$<TARGET_FILE:pfnav>")
add_dependencies(mutation_tests pfnav)
pfnav_warnings(mutation_tests)
gtest_discover_tests(mutation_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 1200)
