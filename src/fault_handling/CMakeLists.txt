find_package(yaml-cpp REQUIRED)
add_library(pfnav_fault_handling src/fault_spec_reader.cpp src/add_faults.cpp src/fault_proof.cpp)
pfnav_module(pfnav_fault_handling fault_handling)
target_link_libraries(pfnav_fault_handling PUBLIC pfnav::petri pfnav::common
                                           PRIVATE pfnav::yaml yaml-cpp)
pfnav_warnings(pfnav_fault_handling)
