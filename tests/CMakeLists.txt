add_subdirectory(common)
add_subdirectory(cli)
add_subdirectory(petri)
add_subdirectory(fault_handling)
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

# The robot's firmware in QEMU (tests/firmware/qemu_test.py, docs/body-bus.md): whole missions
# over a pseudo-terminal, the watchdog, a corrupted line, a restarted PC. Skipped (77) without
# qemu-system-arm or gcc-arm-none-eabi (scripts/setup installs both). Not under the sanitizers:
# the firmware is the same image, and what they check of pfnav's side the link tests cover.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND AND NOT PFNAV_SANITIZE)
  foreach(case missions watchdog corruption restart)
    add_test(NAME firmware.Qemu.${case}
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/firmware/qemu_test.py
                     $<TARGET_FILE:pfnav> ${PROJECT_SOURCE_DIR} ${case})
    set_tests_properties(firmware.Qemu.${case} PROPERTIES
      SKIP_RETURN_CODE 77 TIMEOUT 900 RESOURCE_LOCK qemu LABELS firmware)
  endforeach()
endif()

# `cmake --install` used as a user would (tests/install/install_test.sh, docs/extending.md): the
# tree, the installed command on its own data (also moved elsewhere), the out-of-tree example with
# find_package(pfnav), a program built with pkg-config. Not under the sanitizers: an installed
# sanitized library needs its users to link the sanitizer runtime, which the example does not.
if(NOT PFNAV_SANITIZE)
  foreach(case tree command example pkgconfig)
    add_test(NAME install.${case}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.sh ${CMAKE_BINARY_DIR}
                     ${PROJECT_SOURCE_DIR} ${case})
    set_tests_properties(install.${case} PROPERTIES TIMEOUT 600 LABELS install)
  endforeach()
endif()

# Dependencies point one way (docs/architecture.md): no module includes a module above it.
if(Python3_FOUND)
  add_test(NAME architecture.ModuleDependenciesPointOneWay
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/architecture/module_dependencies.py
                   ${PROJECT_SOURCE_DIR})
endif()
