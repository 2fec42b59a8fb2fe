find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
find_package(nlohmann_json REQUIRED)
# The dashboard (web/dist, built by scripts/setup) compiled in; a new build of it re-runs the glob.
set(PFNAV_WEB_DIST "${PROJECT_SOURCE_DIR}/web/dist")
file(GLOB_RECURSE PFNAV_WEB_DIST_FILES CONFIGURE_DEPENDS "${PFNAV_WEB_DIST}/*")
set(PFNAV_EMBEDDED "${CMAKE_CURRENT_BINARY_DIR}/embedded_assets.cpp")
add_custom_command(
  OUTPUT "${PFNAV_EMBEDDED}"
  COMMAND "${CMAKE_COMMAND}" "-DDIST=${PFNAV_WEB_DIST}" "-DOUT=${PFNAV_EMBEDDED}" -P
          "${PROJECT_SOURCE_DIR}/cmake/embed_assets.cmake"
  DEPENDS ${PFNAV_WEB_DIST_FILES} "${PROJECT_SOURCE_DIR}/cmake/embed_assets.cmake"
  COMMENT "Embedding the dashboard (web/dist)")
add_library(pfnav_monitor src/live_mission.cpp src/fis_json.cpp src/server.cpp "${PFNAV_EMBEDDED}")
pfnav_module(pfnav_monitor monitor)
target_link_libraries(pfnav_monitor PUBLIC pfnav::simulation
                                    PRIVATE PkgConfig::HTTPLIB nlohmann_json::nlohmann_json)
pfnav_warnings(pfnav_monitor)
