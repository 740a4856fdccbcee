add_executable(speed_alert_unit_tests speed_alert_test.cpp)
target_link_libraries(speed_alert_unit_tests PRIVATE aras_speed_alert_core GTest::gtest_main)
target_compile_definitions(speed_alert_unit_tests PRIVATE
  ARAS_SPEED_ALERT_CONFIG_DIR="${ARAS_SOURCE_CONFIG_DIR}/speed_alert")
target_link_libraries(speed_alert_unit_tests PRIVATE aras_warnings)
gtest_discover_tests(speed_alert_unit_tests PROPERTIES TIMEOUT 60)

add_executable(speed_feeder speed_feeder.cpp)
target_link_libraries(speed_feeder PRIVATE aras_runtime)
target_link_libraries(speed_feeder PRIVATE aras_warnings)

add_test(NAME speed_alert.node_warns_on_the_bus
         COMMAND ${SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/speed_alert_node_test.py
                 $<TARGET_FILE:aras-speed-alert> $<TARGET_FILE:speed_feeder>
                 $<TARGET_FILE:aras-clock>)
set_tests_properties(speed_alert.node_warns_on_the_bus PROPERTIES TIMEOUT 300
                     ENVIRONMENT "ARAS_DOMAIN_ID=26")
