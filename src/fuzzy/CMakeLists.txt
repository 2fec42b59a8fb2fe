find_package(muparser REQUIRED)
add_library(pfnav_fuzzy src/term_kinds.cpp src/operators.cpp src/fll_reader.cpp src/fll_writer.cpp src/surface.cpp
                        src/evaluator.cpp src/evaluator_compile.cpp src/fld_table.cpp
                        src/compiled_engine.cpp src/compiled_kernels.cpp src/kernel_path.cpp
                        src/plot.cpp
                        src/fis_reader.cpp src/fis_writer.cpp src/fcl_reader.cpp src/fcl_writer.cpp src/model_format.cpp)
# -fopenmp-simd: the `omp simd` loops (none reassociates a sum: every kernel path must give the
# same bits); -fno-trapping-math -fno-math-errno: the branch-free kernels compute every piece
# and select, which the vectoriser only does when floating-point operations may be speculated
# (no trap, no errno) — values are unchanged, only exception flags, which nothing reads;
# -Wno-psabi: the internal four-double vector helpers are inlined, so the ABI note about
# passing them does not apply.
target_compile_options(pfnav_fuzzy PRIVATE -fopenmp-simd -fno-trapping-math -fno-math-errno
                                           -Wno-psabi)
pfnav_module(pfnav_fuzzy fuzzy)
target_link_libraries(pfnav_fuzzy PUBLIC pfnav::common PRIVATE muparser::muparser)
pfnav_warnings(pfnav_fuzzy)
