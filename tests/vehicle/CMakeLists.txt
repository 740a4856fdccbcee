add_executable(vehicle_unit_tests model_test.cpp options_test.cpp)
target_link_libraries(vehicle_unit_tests PRIVATE aras_vehicle GTest::gtest_main)
# The vehicle section ships in the curve warning's file today.
target_compile_definitions(vehicle_unit_tests PRIVATE
  ARAS_CW_CONFIG_DIR="${ARAS_SOURCE_CONFIG_DIR}/cw")
target_link_libraries(vehicle_unit_tests PRIVATE aras_warnings)
gtest_discover_tests(vehicle_unit_tests PROPERTIES TIMEOUT 60)
