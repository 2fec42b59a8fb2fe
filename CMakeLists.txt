cmake_minimum_required(VERSION 3.25)
project(pfnav VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 99)
set(CMAKE_C_EXTENSIONS OFF)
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
  # GCC 12 reports false -Wrestrict/-Wstringop-overflow on std::string at -O3 (GCC bug 105329),
  # with link-time optimisation at the link too.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(${target} PRIVATE -Wno-restrict)
    target_link_options(${target} PRIVATE -Wno-restrict -Wno-stringop-overflow
                        -Wno-stringop-overread)
  endif()
  if(PFNAV_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

include(GNUInstallDirs)

# A library module (src/NAME/): its headers under include/, usable as pfnav::NAME in this build
# and, once installed, through find_package(pfnav) (cmake/pfnavConfig.cmake.in).
function(pfnav_module target name)
  add_library(pfnav::${name} ALIAS ${target})
  target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                              $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
  install(TARGETS ${target} EXPORT pfnavTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
                                                LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  set_property(GLOBAL APPEND PROPERTY PFNAV_MODULES ${target})
endfunction()

# Shipped data (models/, worlds/) is found beside the program (src/common data_path.hpp): in the
# build tree under share/pfnav, linked to the sources so an edited model is used at once.
file(MAKE_DIRECTORY "${PROJECT_BINARY_DIR}/share/pfnav")
foreach(folder models worlds)
  file(CREATE_LINK "${PROJECT_SOURCE_DIR}/${folder}" "${PROJECT_BINARY_DIR}/share/pfnav/${folder}"
       SYMBOLIC)
endforeach()

find_package(pugixml REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)

if(PFNAV_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()
add_subdirectory(firmware)
add_subdirectory(src/common)
add_subdirectory(src/robot_api)
add_subdirectory(src/yaml)
add_subdirectory(src/petri)
add_subdirectory(src/fault_handling)
add_subdirectory(src/fuzzy)
add_subdirectory(src/navigation)
add_subdirectory(src/mapping)
add_subdirectory(src/world)
add_subdirectory(src/robot)
add_subdirectory(src/perception)
add_subdirectory(src/supervisor)
add_subdirectory(src/simulation)
add_subdirectory(src/link)
add_subdirectory(src/monitor)
add_subdirectory(src/cli)

include(cmake/install.cmake)

if(PFNAV_TESTS)
  add_subdirectory(tests)
endif()
if(PFNAV_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
if(PFNAV_FUZZ)
  add_subdirectory(fuzz)
endif()
