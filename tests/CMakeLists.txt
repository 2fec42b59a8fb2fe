add_subdirectory(petri)
add_subdirectory(fuzzy)
add_subdirectory(navigation)
add_subdirectory(mapping)
add_subdirectory(world)
add_subdirectory(robot)
add_subdirectory(perception)
add_subdirectory(supervisor)
add_subdirectory(realtime)
add_subdirectory(link)
add_subdirectory(monitor)
add_subdirectory(yaml)
add_subdirectory(mutation)

# The dashboard end to end in headless Chromium (web/e2e): skipped (77) without Chromium, the
# npm packages or the dashboard build, which scripts/setup provides.
find_program(PFNAV_NODE node)
if(PFNAV_NODE)
  add_test(NAME dashboard.EndToEndInChromium
           COMMAND ${PFNAV_NODE} ${PROJECT_SOURCE_DIR}/web/e2e/dashboard.test.mjs)
  set_tests_properties(dashboard.EndToEndInChromium PROPERTIES
    ENVIRONMENT "PFNAV_BINARY=$<TARGET_FILE:pfnav>;PFNAV_E2E_ARTIFACTS=${CMAKE_BINARY_DIR}/e2e"
    SKIP_RETURN_CODE 77 TIMEOUT 240)
endif()
