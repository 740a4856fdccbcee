add_executable(gateway_unit_tests dbc_codec_test.cpp)
target_link_libraries(gateway_unit_tests PRIVATE aras_gateway_core GTest::gtest_main)
target_compile_definitions(gateway_unit_tests PRIVATE
  ARAS_CAN_CONFIG_DIR="${ARAS_SOURCE_CONFIG_DIR}/can"
  ARAS_TEST_GATEWAY_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
aras_project_warnings(gateway_unit_tests)
gtest_discover_tests(gateway_unit_tests)
