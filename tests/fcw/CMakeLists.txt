add_executable(fcw_unit_tests collision_warning_test.cpp)
target_link_libraries(fcw_unit_tests PRIVATE aras_fcw_core GTest::gtest_main aras_warnings)
target_compile_definitions(fcw_unit_tests PRIVATE
  ARAS_FCW_CONFIG="${ARAS_SOURCE_CONFIG_DIR}/fcw/fcw.yaml")
gtest_discover_tests(fcw_unit_tests PROPERTIES TIMEOUT 60)
