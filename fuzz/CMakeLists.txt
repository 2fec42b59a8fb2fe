# libFuzzer targets (clang only): cmake --preset fuzz && cmake --build --preset fuzz
add_executable(fuzz_pnml fuzz_pnml.cpp)
target_link_libraries(fuzz_pnml PRIVATE pfnav::petri)
target_compile_options(fuzz_pnml PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(fuzz_pnml PRIVATE -fsanitize=fuzzer,address,undefined)
# The library under test is instrumented too, so coverage guides the fuzzer into the reader.
target_compile_options(pfnav_petri PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
target_compile_options(pfnav_common PRIVATE -fsanitize=fuzzer-no-link,address,undefined)

add_executable(fuzz_fll fuzz_fll.cpp)
target_link_libraries(fuzz_fll PRIVATE pfnav::fuzzy)
target_compile_options(fuzz_fll PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(fuzz_fll PRIVATE -fsanitize=fuzzer,address,undefined)
target_compile_options(pfnav_fuzzy PRIVATE -fsanitize=fuzzer-no-link,address,undefined)

add_executable(fuzz_formats fuzz_formats.cpp)
target_link_libraries(fuzz_formats PRIVATE pfnav::fuzzy)
target_compile_options(fuzz_formats PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(fuzz_formats PRIVATE -fsanitize=fuzzer,address,undefined)

add_executable(fuzz_world fuzz_world.cpp)
target_link_libraries(fuzz_world PRIVATE pfnav::world)
target_compile_options(fuzz_world PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(fuzz_world PRIVATE -fsanitize=fuzzer,address,undefined)
target_compile_options(pfnav_world PRIVATE -fsanitize=fuzzer-no-link,address,undefined)

add_executable(fuzz_link fuzz_link.cpp)
target_link_libraries(fuzz_link PRIVATE pfnav::link_c)
target_compile_options(fuzz_link PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(fuzz_link PRIVATE -fsanitize=fuzzer,address,undefined)
target_compile_options(pfnav_link_c PRIVATE -fsanitize=fuzzer-no-link,address,undefined)

add_executable(fuzz_models fuzz_models.cpp)
target_link_libraries(fuzz_models PRIVATE pfnav::simulation pfnav::link pfnav::robot)
target_compile_options(fuzz_models PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(fuzz_models PRIVATE -fsanitize=fuzzer,address,undefined)
target_compile_options(pfnav_supervisor PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
target_compile_options(pfnav_robot PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
target_compile_options(pfnav_yaml PRIVATE -fsanitize=fuzzer-no-link,address,undefined)

add_executable(fuzz_queries fuzz_queries.cpp)
target_link_libraries(fuzz_queries PRIVATE pfnav::petri)
target_compile_options(fuzz_queries PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(fuzz_queries PRIVATE -fsanitize=fuzzer,address,undefined)
