# Outputs opened by the clients people use on them, with Debian's own Python (/usr/bin/python3)
# and its packages (tools/install-deps): meshio, h5py, PyYAML, jsonschema.
foreach(test meshio_series dump_while_running dump_docs scenario_pyyaml interrupt_resume
    scenario_json_schema)
  add_test(NAME clients.${test}
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/${test}_test.py $<TARGET_FILE:glasssim>
            ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/${test})
  set_tests_properties(clients.${test} PROPERTIES LABELS unit TIMEOUT 300)
endforeach()
