add_executable(petri_bench petri_bench.cpp)
target_link_libraries(petri_bench PRIVATE pfnav::petri benchmark::benchmark)
target_include_directories(petri_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(petri_bench PRIVATE PFNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
pfnav_warnings(petri_bench)

add_executable(fis_bench fis_bench.cpp)
target_link_libraries(fis_bench PRIVATE pfnav::fuzzy benchmark::benchmark)
target_compile_definitions(fis_bench PRIVATE PFNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
pfnav_warnings(fis_bench)

add_executable(world_bench world_bench.cpp)
target_link_libraries(world_bench PRIVATE pfnav::robot benchmark::benchmark)
target_compile_definitions(world_bench PRIVATE PFNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
pfnav_warnings(world_bench)

add_executable(link_bench link_bench.cpp)
target_link_libraries(link_bench PRIVATE pfnav::link benchmark::benchmark)
pfnav_warnings(link_bench)
