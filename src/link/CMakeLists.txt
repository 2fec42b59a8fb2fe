find_package(yaml-cpp REQUIRED)
find_package(Threads REQUIRED)
add_library(pfnav_link src/wire.cpp src/uri.cpp src/udp_transport.cpp src/serial_transport.cpp
                       src/inproc_transport.cpp src/link_faults.cpp src/linked_robot.cpp
                       src/emulator.cpp src/rc100_link.cpp src/link_key.cpp src/body_bus.cpp)
pfnav_module(pfnav_link link)
target_link_libraries(pfnav_link PUBLIC pfnav::link_c pfnav::robot pfnav::robot_api
                                        pfnav::common Threads::Threads
                                 PRIVATE pfnav::yaml yaml-cpp)
pfnav_warnings(pfnav_link)
