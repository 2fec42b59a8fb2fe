# An out-of-tree project on an installed pfnav: its own activities and guard variable, its own
# robot behind pfnav's RobotPort, a mission of its own net run by pfnav's supervisor.
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<pfnav's install prefix> && cmake --build build
#   build/custom-activity
cmake_minimum_required(VERSION 3.25)
project(pfnav_custom_activity LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(pfnav 0.1 REQUIRED)

add_executable(custom-activity main.cpp)
# pfnav::robot for the Sharp sensor model the example robot reads its IR counts through.
target_link_libraries(custom-activity PRIVATE pfnav::supervisor pfnav::robot)
target_compile_options(custom-activity PRIVATE -Wall -Wextra -Werror)
# The mission files beside the program, so that it runs from any folder; pfnav's shipped models
# where find_package found them.
target_compile_definitions(custom-activity PRIVATE
                           MISSION_DIR="${CMAKE_CURRENT_SOURCE_DIR}/mission"
                           PFNAV_DATA_DIR="${pfnav_DATA_DIR}")
