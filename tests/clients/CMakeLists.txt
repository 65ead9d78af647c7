# Outputs opened by the clients people use on them, with Debian's own Python (/usr/bin/python3)
# and its packages (tools/install-deps): meshio, h5py, PyYAML, jsonschema.
foreach(test meshio_series dump_while_running dump_docs scenario_pyyaml interrupt_resume
    scenario_json_schema)
  add_test(NAME clients.${test}
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/${test}_test.py $<TARGET_FILE:glasssim>
            ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/${test})
  set_tests_properties(clients.${test} PROPERTIES LABELS unit TIMEOUT 300)
endforeach()

# tools/docs-frames, the maker of docs/physics.md's before/after frames, end to end on its cheapest
# figure (a cold piece falling to the floor: run, render, h5py, PIL; a few seconds), with its check
# that the frames show what the docs say. Its output goes here, not to docs/images/.
add_test(NAME clients.docs_frames
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/docs-frames
          --glasssim $<TARGET_FILE:glasssim> --only cold-glass --work ${CMAKE_CURRENT_BINARY_DIR}/docs_frames
          --images ${CMAKE_CURRENT_BINARY_DIR}/docs_frames)
set_tests_properties(clients.docs_frames PROPERTIES LABELS unit TIMEOUT 300)

# ParaView itself where it is installed (Debian's paraview + python3-paraview + xvfb, about 1.2 GB,
# so not in tools/install-deps or CI, where the test shows as skipped): OpenDataFile on the
# sidecar, as the GUI opens it.
add_test(NAME clients.paraview_series
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/paraview_run.sh $<TARGET_FILE:glasssim>
          ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/paraview_series)
set_tests_properties(clients.paraview_series PROPERTIES LABELS unit TIMEOUT 300 SKIP_RETURN_CODE 77)
