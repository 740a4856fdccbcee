add_executable(hmi_unit_tests hmi_manager_test.cpp)
target_link_libraries(hmi_unit_tests PRIVATE aras_hmi_core GTest::gtest_main aras_warnings)
target_compile_definitions(hmi_unit_tests PRIVATE
  ARAS_HMI_CONFIG="${ARAS_SOURCE_CONFIG_DIR}/hmi/hmi.yaml")
gtest_discover_tests(hmi_unit_tests PROPERTIES TIMEOUT 60)

add_test(NAME hmi.node_shows_a_killed_function_unavailable
         COMMAND ${SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/hmi_node_test.py
                 ${ARAS_CURVE_WARNING_CHAIN})
set_tests_properties(hmi.node_shows_a_killed_function_unavailable PROPERTIES TIMEOUT 120
                     ENVIRONMENT "ARAS_DOMAIN_ID=34")
