# Outputs opened by the clients people use on them, with Debian's own Python (/usr/bin/python3)
# and its packages (tools/install-deps): meshio, h5py, PyYAML, jsonschema.
foreach(test meshio_series dump_while_running dump_docs scenario_pyyaml interrupt_resume
    scenario_json_schema)
  add_test(NAME clients.${test}
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/${test}_test.py $<TARGET_FILE:glasssim>
            ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/${test})
  set_tests_properties(clients.${test} PROPERTIES LABELS unit TIMEOUT 300)
endforeach()

# ParaView itself where it is installed (Debian's paraview + python3-paraview + xvfb, about 1.2 GB,
# so not in tools/install-deps or CI, where the test shows as skipped): OpenDataFile on the
# sidecar, as the GUI opens it.
add_test(NAME clients.paraview_series
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/paraview_run.sh $<TARGET_FILE:glasssim>
          ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/paraview_series)
set_tests_properties(clients.paraview_series PROPERTIES LABELS unit TIMEOUT 300 SKIP_RETURN_CODE 77)
