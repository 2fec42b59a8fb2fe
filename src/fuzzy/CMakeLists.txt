find_package(muparser REQUIRED)
add_library(pfnav_fuzzy src/term_kinds.cpp src/operators.cpp src/fll_reader.cpp src/fll_writer.cpp
                        src/evaluator.cpp src/plot.cpp)
add_library(pfnav::fuzzy ALIAS pfnav_fuzzy)
target_include_directories(pfnav_fuzzy PUBLIC include)
target_link_libraries(pfnav_fuzzy PUBLIC pfnav::common PRIVATE muparser::muparser)
pfnav_warnings(pfnav_fuzzy)
