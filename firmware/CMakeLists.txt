# The robot's side of the link protocol, C99. pfnav links the same code for the PC's side.
add_library(pfnav_link_c STATIC src/pfnav_link.c src/pfnav_dxl.c)
set_target_properties(pfnav_link_c PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
pfnav_module(pfnav_link_c link_c)
target_compile_options(pfnav_link_c PRIVATE -Wall -Wextra -Wpedantic -Wconversion
                                            $<$<BOOL:${PFNAV_WERROR}>:-Werror>)

if(PFNAV_TESTS)
  add_executable(firmware_vectors tests/test_vectors.c)
  set_target_properties(firmware_vectors PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
  target_link_libraries(firmware_vectors PRIVATE pfnav_link_c)
  target_compile_options(firmware_vectors PRIVATE -Wall -Wextra $<$<BOOL:${PFNAV_WERROR}>:-Werror>)
  add_test(NAME firmware.TestVectors
           COMMAND firmware_vectors ${CMAKE_CURRENT_SOURCE_DIR}/test-vectors.txt)
endif()
