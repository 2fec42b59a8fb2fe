add_library(pfnav_common src/diagnostic.cpp src/text.cpp)
add_library(pfnav::common ALIAS pfnav_common)
target_include_directories(pfnav_common PUBLIC include)
pfnav_warnings(pfnav_common)
