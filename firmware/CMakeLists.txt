# The robot's side of the link protocol, C99. pfnav links the same code for the PC's side.
add_library(pfnav_link_c STATIC src/pfnav_link.c src/pfnav_dxl.c src/pfnav_motion.c)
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

  # The motion player on a book converted from the test's own .mtn at build time.
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  set(motions ${CMAKE_CURRENT_SOURCE_DIR}/tests/motions)
  set(converter ${CMAKE_CURRENT_SOURCE_DIR}/tools/mtn-to-c.py)
  add_custom_command(
    OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/sample_book.c
    COMMAND Python3::Interpreter ${converter} ${motions}/sample.mtn ${motions}/sample.map -o
            ${CMAKE_CURRENT_BINARY_DIR}/sample_book.c
    DEPENDS ${converter} ${motions}/sample.mtn ${motions}/sample.map
    COMMENT "mtn-to-c.py: the test motion book")
  add_executable(firmware_motion tests/test_motion.c ${CMAKE_CURRENT_BINARY_DIR}/sample_book.c)
  set_target_properties(firmware_motion PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
  target_link_libraries(firmware_motion PRIVATE pfnav_link_c)
  target_compile_options(firmware_motion PRIVATE -Wall -Wextra -Wconversion
                                                 $<$<BOOL:${PFNAV_WERROR}>:-Werror>)
  add_test(NAME firmware.MotionPlayer COMMAND firmware_motion)

  # Bad motion files: the error names the file and line (no traceback), and nothing is written.
  set(rejections
      "link=bad-link.mtn:31: error: page 5's exit page 12 does not exist"
      "step=bad-step.mtn:22: error: step position: 1024 is outside 0..1023"
      "unclosed=bad-unclosed.mtn:49: error: page_begin without page_end"
      "map-unknown=bad-map-unknown.map:2: error: no page is named 'Nowhere'"
      "map-nopage=bad-map-nopage.map:2: error: turn_left needs page=")
  foreach(rejection IN LISTS rejections)
    string(REGEX MATCH "^([^=]*)=(.*)$" _ "${rejection}")
    set(bad ${CMAKE_MATCH_1})
    set(message ${CMAKE_MATCH_2})
    if(bad MATCHES "^map-")
      set(inputs ${motions}/sample.mtn ${motions}/bad-${bad}.map)
    else()
      set(inputs ${motions}/bad-${bad}.mtn ${motions}/sample.map)
    endif()
    add_test(NAME firmware.MtnToCRejects.${bad}
             COMMAND Python3::Interpreter ${converter} ${inputs} -o
                     ${CMAKE_CURRENT_BINARY_DIR}/rejected-${bad}.c)
    set_tests_properties(firmware.MtnToCRejects.${bad} PROPERTIES PASS_REGULAR_EXPRESSION
                         "${message}" FAIL_REGULAR_EXPRESSION "Traceback")
  endforeach()
endif()
