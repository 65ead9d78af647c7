# The layering (docs/architecture.md): the source tree's includes go the allowed way, and the check
# itself fails on a wrong-way include.
add_test(NAME Layers.SourceTreeIncludes
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR}
                 -P ${PROJECT_SOURCE_DIR}/tools/check-layers.cmake)
add_test(NAME Layers.CheckRejectsWrongWayIncludes
         COMMAND ${CMAKE_COMMAND} -DCHECKER=${PROJECT_SOURCE_DIR}/tools/check-layers.cmake
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/fixtures
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layers_test.cmake)
set_tests_properties(Layers.SourceTreeIncludes Layers.CheckRejectsWrongWayIncludes
                     PROPERTIES LABELS unit)
