# The README's first command, short: the whole chain on the bus in lockstep.
add_test(NAME deploy.demo_runs_the_whole_chain
         COMMAND ${SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/demo_test.py
                 ${CMAKE_SOURCE_DIR}/deploy/demo.sh ${CMAKE_BINARY_DIR})
set_tests_properties(deploy.demo_runs_the_whole_chain PROPERTIES TIMEOUT 600
                     ENVIRONMENT "ARAS_DOMAIN_ID=33")

# The whole chain on the shipped scenarios: each function fires where it must and only there.
add_test(NAME deploy.chain_warns_where_each_function_must
         COMMAND ${SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/chain_test.py
                 $<TARGET_FILE:aras-launch> ${CMAKE_BINARY_DIR} ${ARAS_SOURCE_CONFIG_DIR})
set_tests_properties(deploy.chain_warns_where_each_function_must PROPERTIES TIMEOUT 1200
                     ENVIRONMENT "ARAS_DOMAIN_ID=35")

# The vehicle's systemd units: as generated from config/launch/vehicle.yaml, installed into a
# staging root, verified by systemd-analyze and rated below 3.0 by its security audit.
add_test(NAME deploy.systemd_units_verify_and_are_confined
         COMMAND ${SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/systemd_units_test.py
                 $<TARGET_FILE:aras-launch> ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties(deploy.systemd_units_verify_and_are_confined PROPERTIES TIMEOUT 300)
