add_executable(hmi_unit_tests hmi_manager_test.cpp)
target_link_libraries(hmi_unit_tests PRIVATE aras_hmi_core GTest::gtest_main aras_warnings)
target_compile_definitions(hmi_unit_tests PRIVATE
  ARAS_HMI_CONFIG="${ARAS_SOURCE_CONFIG_DIR}/hmi/hmi.yaml")
gtest_discover_tests(hmi_unit_tests PROPERTIES TIMEOUT 60)
