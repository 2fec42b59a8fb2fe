find_package(yaml-cpp REQUIRED)
find_package(Threads REQUIRED)
add_library(pfnav_link src/wire.cpp src/uri.cpp src/udp_transport.cpp src/serial_transport.cpp
                       src/inproc_transport.cpp src/link_faults.cpp src/linked_robot.cpp
                       src/emulator.cpp src/rc100_link.cpp src/link_key.cpp src/body_bus.cpp)
add_library(pfnav::link ALIAS pfnav_link)
target_include_directories(pfnav_link PUBLIC include)
target_link_libraries(pfnav_link PUBLIC pfnav::link_c pfnav::robot pfnav::supervisor
                                        pfnav::common Threads::Threads
                                 PRIVATE pfnav::yaml yaml-cpp)
target_compile_definitions(pfnav_link PRIVATE PFNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
pfnav_warnings(pfnav_link)
