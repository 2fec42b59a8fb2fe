cmake_minimum_required(VERSION 3.25)
project(pfnav VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(PFNAV_TESTS "Build the unit tests" ON)
option(PFNAV_BENCH "Build the benchmarks (Google Benchmark)" ON)
option(PFNAV_WERROR "Treat warnings as errors" ON)
option(PFNAV_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PFNAV_FUZZ "Build libFuzzer targets (needs clang)" OFF)

# Floating-point contraction changes results across compilers; determinism is a contract.
add_compile_options(-ffp-contract=off)
if(PFNAV_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
  add_compile_definitions(PFNAV_SANITIZED=1)
endif()

# Warnings are PRIVATE per target (see pfnav_warnings()).
function(pfnav_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                           -Wno-sign-conversion -Wnon-virtual-dtor)
  # GCC 12 reports false -Wrestrict/-Warray-bounds on std::string at -O3 (GCC bug 105329).
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(${target} PRIVATE -Wno-restrict)
  endif()
  if(PFNAV_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

find_package(pugixml REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)

add_subdirectory(src/common)
add_subdirectory(src/petri)
add_subdirectory(src/fuzzy)
add_subdirectory(src/navigation)
add_subdirectory(src/cli)

if(PFNAV_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
if(PFNAV_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
if(PFNAV_FUZZ)
  add_subdirectory(fuzz)
endif()
