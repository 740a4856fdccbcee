add_executable(runtime_unit_tests config_test.cpp health_test.cpp qos_profiles_test.cpp
                                  json_writer_test.cpp)
target_link_libraries(runtime_unit_tests PRIVATE aras_runtime GTest::gtest_main)
target_compile_definitions(runtime_unit_tests PRIVATE
  ARAS_PROFILES_FILE="${ARAS_SOURCE_CONFIG_DIR}/dds/aras_profiles.xml"
  ARAS_VEHICLE_PROFILES_FILE="${ARAS_SOURCE_CONFIG_DIR}/dds/vehicle_participant.xml")
target_link_libraries(runtime_unit_tests PRIVATE aras_warnings)
gtest_discover_tests(runtime_unit_tests PROPERTIES ENVIRONMENT "ARAS_DOMAIN_ID=11")

add_executable(bus_probe bus_probe.cpp)
target_link_libraries(bus_probe PRIVATE aras_runtime)
target_link_libraries(bus_probe PRIVATE aras_warnings)

# Multi-process: two processes exchange a topic; the publisher is SIGKILLed; the subscriber must
# report the deadline miss within 3 periods and the writer's loss in under a second.
# Each scenario of node_process_test.py on its own DDS domain, so they can run in parallel.
set(domain 12)
foreach(scenario publisher_killed systemd_notify_and_sigterm bad_config_exits_before_bus
                 startup_timeout)
  add_test(NAME runtime.${scenario}
           COMMAND ${SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/node_process_test.py
                   $<TARGET_FILE:bus_probe> ${scenario})
  # Real-time behaviour: run alone, not beside a CPU-bound unit test.
  set_tests_properties(runtime.${scenario} PROPERTIES TIMEOUT 60 RUN_SERIAL TRUE
                       ENVIRONMENT "ARAS_DOMAIN_ID=${domain}")
  math(EXPR domain "${domain} + 1")
endforeach()

add_test(NAME runtime.bus_documentation_matches_code
         COMMAND ${SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/bus_doc_test.py
                 $<TARGET_FILE:aras-topic> ${CMAKE_SOURCE_DIR}/README.md
                 ${ARAS_SOURCE_CONFIG_DIR}/dds/aras_profiles.xml)
set_tests_properties(runtime.bus_documentation_matches_code PROPERTIES
                     ENVIRONMENT "ARAS_DOMAIN_ID=17" TIMEOUT 60)
