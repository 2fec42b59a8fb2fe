# models/supervisor-robust.pnml must be exactly what `pfnav net add-faults` makes of the paper's
# net with models/fault-handling-robust.yaml (docs/fault-handling.md).
execute_process(COMMAND ${PFNAV} net add-faults ${SOURCE}/models/supervisor-paper.pnml
                        --spec ${SOURCE}/models/fault-handling-robust.yaml -o ${OUT}
                RESULT_VARIABLE status OUTPUT_VARIABLE report ERROR_VARIABLE errors)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "pfnav net add-faults failed (${status}):\n${report}${errors}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${OUT} ${SOURCE}/models/supervisor-robust.pnml
                RESULT_VARIABLE differ)
if(NOT differ EQUAL 0)
  message(FATAL_ERROR "models/supervisor-robust.pnml is not the output of pfnav net add-faults "
                      "(compare it with ${OUT}); regenerate it:\n  pfnav net add-faults "
                      "models/supervisor-paper.pnml --spec models/fault-handling-robust.yaml "
                      "-o models/supervisor-robust.pnml")
endif()
message(STATUS "${report}")
