add_library(pfnav_common src/diagnostic.cpp src/text.cpp src/data_path.cpp)
pfnav_module(pfnav_common common)
# The last place shipped data is looked for (data_path.hpp): where `cmake --install` puts it.
target_compile_definitions(pfnav_common PRIVATE
                           PFNAV_INSTALL_DATADIR="${CMAKE_INSTALL_FULL_DATADIR}/pfnav")
pfnav_warnings(pfnav_common)
