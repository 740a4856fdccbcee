add_executable(topic_unit_tests rate_meter_test.cpp)
target_link_libraries(topic_unit_tests PRIVATE aras_topic_core GTest::gtest_main)
target_link_libraries(topic_unit_tests PRIVATE aras_warnings)
gtest_discover_tests(topic_unit_tests)

# aras-topic against a live publisher: list, echo --json (IDL field names), hz.
add_test(NAME topic.cli_against_live_bus
         COMMAND ${SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/topic_cli_test.py
                 $<TARGET_FILE:aras-topic> $<TARGET_FILE:bus_probe>
                 ${CMAKE_SOURCE_DIR}/idl)
set_tests_properties(topic.cli_against_live_bus PROPERTIES TIMEOUT 90
                     ENVIRONMENT "ARAS_DOMAIN_ID=16")
