add_executable(fault_handling_tests test_fault_spec.cpp test_add_faults.cpp test_fault_proof.cpp)
target_link_libraries(fault_handling_tests PRIVATE pfnav::fault_handling pfnav::petri GTest::gtest_main)
target_include_directories(fault_handling_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(fault_handling_tests PRIVATE PFNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
pfnav_warnings(fault_handling_tests)
gtest_discover_tests(fault_handling_tests DISCOVERY_TIMEOUT 60)

# The shipped robust net is the transformation's output on the paper's net, byte for byte.
add_test(NAME models.RobustNetIsGeneratedFromThePaperNet
         COMMAND ${CMAKE_COMMAND} -DPFNAV=$<TARGET_FILE:pfnav> -DSOURCE=${PROJECT_SOURCE_DIR}
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/supervisor-robust.pnml
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/robust_net_is_generated.cmake)
