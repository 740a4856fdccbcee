add_executable(launch_unit_tests launch_file_test.cpp systemd_units_test.cpp)
target_link_libraries(launch_unit_tests PRIVATE aras_launch_core GTest::gtest_main aras_warnings)
gtest_discover_tests(launch_unit_tests PROPERTIES TIMEOUT 60)

add_test(NAME launch.starts_in_order_ends_with_main_and_names_the_dead
         COMMAND ${SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/launcher_test.py
                 $<TARGET_FILE:aras-launch>)
set_tests_properties(launch.starts_in_order_ends_with_main_and_names_the_dead PROPERTIES TIMEOUT 120)

# Readiness by health with real nodes on the bus (wall clock).
add_test(NAME launch.ready_by_health_waits_for_the_state_it_names
         COMMAND ${SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/launch_health_test.py
                 $<TARGET_FILE:aras-launch> $<TARGET_FILE:aras-ridesim> $<TARGET_FILE:aras-gateway>
                 $<TARGET_FILE:aras-fusion> $<TARGET_FILE:aras-topic> ${ARAS_SOURCE_CONFIG_DIR})
set_tests_properties(launch.ready_by_health_waits_for_the_state_it_names PROPERTIES TIMEOUT 180
                     ENVIRONMENT "ARAS_DOMAIN_ID=36")
