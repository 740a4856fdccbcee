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

# The chain split across two ECUs (network namespaces, a veth pair, UDPv4 only): a cut link shows
# the curve warning UNAVAILABLE within 300 ms, a restored one brings it back within 2 s.
add_test(NAME deploy.two_ecus_survive_a_cut_link
         COMMAND ${SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/multi_ecu_test.py
                 ${ARAS_CURVE_WARNING_CHAIN})
set_tests_properties(deploy.two_ecus_survive_a_cut_link PROPERTIES TIMEOUT 180
                     ENVIRONMENT "ARAS_DOMAIN_ID=41")

# Every component SIGKILLed in turn and restarted as systemd would: its dependants UNAVAILABLE
# within 300 ms, the chain back within 2 s, the recorder's log without a gap of its own.
add_test(NAME deploy.every_component_killed_and_restarted
         COMMAND ${SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/faults_test.py ${CMAKE_BINARY_DIR}
                 ${ARAS_SOURCE_CONFIG_DIR} ${CMAKE_SOURCE_DIR}/tests/mcap/reader/check.mjs
                 ${CMAKE_BINARY_DIR}/npm/node_modules)
set_tests_properties(deploy.every_component_killed_and_restarted PROPERTIES TIMEOUT 300
                     ENVIRONMENT "ARAS_DOMAIN_ID=42")

# Every component started last once (until then its dependants UNAVAILABLE, the rest running),
# then the CAN bus silent: every function UNAVAILABLE within 300 ms.
add_test(NAME deploy.every_component_started_last_and_a_silent_can_bus
         COMMAND ${SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/start_order_test.py ${CMAKE_BINARY_DIR}
                 ${ARAS_SOURCE_CONFIG_DIR})
set_tests_properties(deploy.every_component_started_last_and_a_silent_can_bus PROPERTIES
                     TIMEOUT 300 ENVIRONMENT "ARAS_DOMAIN_ID=43")

# DDS-Security: the chain on its identities works; no identity, another CA's, or another
# component's identity neither reads nor publishes what it is not granted. Alone: beside other
# tests, Fast DDS 2.9 sometimes never pairs the restarted gateway (README, DDS-Security).
add_test(NAME deploy.dds_security_admits_only_what_each_identity_is_granted
         COMMAND ${SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/dds_security_test.py
                 ${CMAKE_SOURCE_DIR}/deploy/dds-security ${CMAKE_BINARY_DIR} ${ARAS_SOURCE_CONFIG_DIR})
set_tests_properties(deploy.dds_security_admits_only_what_each_identity_is_granted PROPERTIES
                     TIMEOUT 300 RUN_SERIAL TRUE ENVIRONMENT "ARAS_DOMAIN_ID=44")

# The soak, short: the demo's chain in lockstep for 120 simulated seconds on a long road of
# S-bends, no process's RSS growing by more than 8 MB after the first 30 % of the run. The hour
# is a benchmark run by hand (tests/deploy/soak.py BUILD 3600).
add_test(NAME deploy.soak_short_keeps_every_process_rss_flat
         COMMAND ${SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/soak.py ${CMAKE_BINARY_DIR} 120 8)
set_tests_properties(deploy.soak_short_keeps_every_process_rss_flat PROPERTIES TIMEOUT 900
                     ENVIRONMENT "ARAS_DOMAIN_ID=47")
