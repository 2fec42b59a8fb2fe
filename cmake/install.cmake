# `cmake --install`: the pfnav command, every module's library and headers, the shipped models
# and worlds under share/pfnav (where an installed pfnav finds them), a CMake package
# (find_package(pfnav): targets pfnav::supervisor, pfnav::world, ...) and a pkg-config file.
include(CMakePackageConfigHelpers)

install(DIRECTORY "${PROJECT_SOURCE_DIR}/models" "${PROJECT_SOURCE_DIR}/worlds"
        DESTINATION "${CMAKE_INSTALL_DATADIR}/pfnav")
install(FILES "${PROJECT_SOURCE_DIR}/README.md" DESTINATION "${CMAKE_INSTALL_DOCDIR}")

set(PFNAV_CMAKE_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/pfnav")
install(EXPORT pfnavTargets NAMESPACE pfnav:: DESTINATION "${PFNAV_CMAKE_DIR}")
configure_package_config_file("${PROJECT_SOURCE_DIR}/cmake/pfnavConfig.cmake.in"
                              "${PROJECT_BINARY_DIR}/pfnavConfig.cmake"
                              INSTALL_DESTINATION "${PFNAV_CMAKE_DIR}"
                              PATH_VARS CMAKE_INSTALL_DATADIR)
write_basic_package_version_file("${PROJECT_BINARY_DIR}/pfnavConfigVersion.cmake"
                                 COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/pfnavConfig.cmake"
              "${PROJECT_BINARY_DIR}/pfnavConfigVersion.cmake"
        DESTINATION "${PFNAV_CMAKE_DIR}")

# pkg-config: the libraries are static, so every module is listed, users first.
get_property(pfnav_modules GLOBAL PROPERTY PFNAV_MODULES)
set(PFNAV_PC_LIBS "")
foreach(module IN ITEMS monitor link simulation supervisor mapping navigation perception robot
                        world robot_api fault_handling petri fuzzy yaml common link_c)
  set(target "pfnav_${module}")
  if(NOT target IN_LIST pfnav_modules)
    message(FATAL_ERROR "cmake/install.cmake lists ${target}, which is no pfnav module")
  endif()
  string(APPEND PFNAV_PC_LIBS " -l${target}")
endforeach()
list(LENGTH pfnav_modules pfnav_module_count)
if(NOT pfnav_module_count EQUAL 16)
  message(FATAL_ERROR "cmake/install.cmake: a module was added; list it for pfnav.pc")
endif()
# The prefix relative to the .pc file, so that a moved install tree still works.
if(IS_ABSOLUTE "${CMAKE_INSTALL_LIBDIR}")
  set(PFNAV_PC_PREFIX "${CMAKE_INSTALL_PREFIX}")
else()
  string(REGEX REPLACE "[^/]+" ".." pfnav_up "${CMAKE_INSTALL_LIBDIR}/pkgconfig")
  set(PFNAV_PC_PREFIX "\${pcfiledir}/${pfnav_up}")
endif()
configure_file("${PROJECT_SOURCE_DIR}/cmake/pfnav.pc.in" "${PROJECT_BINARY_DIR}/pfnav.pc" @ONLY)
install(FILES "${PROJECT_BINARY_DIR}/pfnav.pc" DESTINATION "${CMAKE_INSTALL_LIBDIR}/pkgconfig")
