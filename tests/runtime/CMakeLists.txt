add_executable(runtime_unit_tests config_test.cpp health_test.cpp qos_profiles_test.cpp clock_test.cpp
                                  node_loop_test.cpp serialized_test.cpp log_test.cpp
                                  json_test.cpp fields_test.cpp sample_json_test.cpp
                                  instance_owners_test.cpp)
target_link_libraries(runtime_unit_tests PRIVATE aras_runtime GTest::gtest_main)
target_compile_definitions(runtime_unit_tests PRIVATE
  ARAS_PROFILES_FILE="${ARAS_SOURCE_CONFIG_DIR}/dds/aras_profiles.xml"
  ARAS_TOPIC_PROFILES_FILE="${ARAS_TOPIC_PROFILES}"
  ARAS_VEHICLE_PROFILES_FILE="${ARAS_SOURCE_CONFIG_DIR}/dds/vehicle_participant.xml")
target_link_libraries(runtime_unit_tests PRIVATE aras_warnings)
gtest_discover_tests(runtime_unit_tests PROPERTIES ENVIRONMENT "ARAS_DOMAIN_ID=11")

add_executable(bus_probe bus_probe.cpp)
target_link_libraries(bus_probe PRIVATE aras_runtime)
target_link_libraries(bus_probe PRIVATE aras_warnings)

# Multi-process: two processes exchange a topic; the publisher is SIGKILLed; the subscriber must
# report the deadline miss within its deadline plus two periods and the writer's loss in under a
# second.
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
                 ${CMAKE_SOURCE_DIR}/README.md ${ARAS_BUS_TABLE_MARKDOWN})
set_tests_properties(runtime.bus_documentation_matches_code PROPERTIES TIMEOUT 60)

# A topic paired with another type does not compile: the correct pairing is built with the
# suite, the wrong one only by the test, which expects the compiler to reject that line.
add_executable(topic_type_pairing topic_type_pairing.cpp)
target_link_libraries(topic_type_pairing PRIVATE aras_runtime aras_warnings)
add_library(topic_type_pairing_wrong OBJECT EXCLUDE_FROM_ALL topic_type_pairing.cpp)
target_link_libraries(topic_type_pairing_wrong PRIVATE aras_runtime)
target_compile_definitions(topic_type_pairing_wrong PRIVATE ARAS_WRONG_PAIRING)
add_test(NAME runtime.wrong_topic_type_pairing_does_not_compile
         COMMAND sh -c "out=$('${CMAKE_COMMAND}' --build '${CMAKE_BINARY_DIR}' --target topic_type_pairing_wrong 2>&1); code=$?; echo \"$out\" | grep -E 'error' | head -3; [ $code -ne 0 ] && echo \"$out\" | grep -q 'topic_type_pairing.cpp:8:.*error'")
set_tests_properties(runtime.wrong_topic_type_pairing_does_not_compile PROPERTIES TIMEOUT 120)

# Another supplier's participant that registers none of our types (Fast DDS only, no aras_idl)
# must survive discovering our endpoints.
add_executable(foreign_participant foreign_participant.cpp)
target_link_libraries(foreign_participant PRIVATE fastrtps fastcdr Threads::Threads aras_warnings)
add_test(NAME runtime.foreign_participant_survives_our_bus
         COMMAND ${SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/foreign_participant_test.py
                 $<TARGET_FILE:foreign_participant> $<TARGET_FILE:bus_probe>
                 $<TARGET_FILE:aras-topic> ${ARAS_SOURCE_CONFIG_DIR}/dds/aras_profiles.xml)
set_tests_properties(runtime.foreign_participant_survives_our_bus PROPERTIES TIMEOUT 120
                     ENVIRONMENT "ARAS_DOMAIN_ID=18")

add_executable(lockstep_rider lockstep_rider.cpp)
target_link_libraries(lockstep_rider PRIVATE aras_runtime aras_warnings)
# Lockstep behaviour: judged in simulated time, so it may run beside anything (it runs a CPU hog
# of its own); a lockstep_timeout short enough that the failing participant is named quickly.
add_test(NAME runtime.lockstep_chain_is_deterministic
         COMMAND ${SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/lockstep_test.py
                 $<TARGET_FILE:aras-clock> $<TARGET_FILE:lockstep_rider>
                 $<TARGET_FILE:aras-road-node> $<TARGET_FILE:aras-cw>)
set_tests_properties(runtime.lockstep_chain_is_deterministic PROPERTIES TIMEOUT 900
                     ENVIRONMENT "ARAS_DOMAIN_ID=19")

add_test(NAME runtime.two_writers_of_one_instance_are_a_fault
         COMMAND ${SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/duplicate_writer_test.py
                 $<TARGET_FILE:bus_probe> $<TARGET_FILE:aras-topic>)
set_tests_properties(runtime.two_writers_of_one_instance_are_a_fault PROPERTIES TIMEOUT 90
                     ENVIRONMENT "ARAS_DOMAIN_ID=24")

# A writer owns the instance of its partition: a rogue writing another's is refused by readers.
add_test(NAME runtime.readers_take_an_instance_from_its_owner_only
         COMMAND ${SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/instance_owner_test.py
                 $<TARGET_FILE:bus_probe> $<TARGET_FILE:aras-topic>)
set_tests_properties(runtime.readers_take_an_instance_from_its_owner_only PROPERTIES TIMEOUT 90
                     ENVIRONMENT "ARAS_DOMAIN_ID=48")

# A restarted reader is heard at once (the profiles' transports, aras_profiles.xml).
add_test(NAME runtime.a_restarted_reader_is_heard_at_once
         COMMAND ${SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/restart_test.py
                 $<TARGET_FILE:aras-clock> $<TARGET_FILE:aras-topic>)
set_tests_properties(runtime.a_restarted_reader_is_heard_at_once PROPERTIES TIMEOUT 90
                     ENVIRONMENT "ARAS_DOMAIN_ID=50")

# The command lines (cli.hpp, run_node.hpp): unit tests of the parser's error style, and every
# converted program's --help and one-line, exit-2 errors for a bad flag, a missing value and a
# stray word.
add_executable(cli_unit_tests cli_test.cpp)
target_link_libraries(cli_unit_tests PRIVATE aras_config GTest::gtest_main aras_warnings)
gtest_discover_tests(cli_unit_tests TEST_PREFIX cli.)
# Process limits too small for a node: one line naming them, not an abort.
add_test(NAME runtime.small_limits_are_one_line
         COMMAND ${SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/small_limits_test.py
                 $<TARGET_FILE:bus_probe>)
set_tests_properties(runtime.small_limits_are_one_line PROPERTIES TIMEOUT 60
                     ENVIRONMENT "ARAS_DOMAIN_ID=29")

# A killed writer of one instance of a keyed topic is named by its readers, on the bus.
add_test(NAME runtime.a_lost_instance_writer_is_named_by_readers
         COMMAND ${SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/silent_instance_test.py
                 $<TARGET_FILE:bus_probe> $<TARGET_FILE:aras-topic>)
set_tests_properties(runtime.a_lost_instance_writer_is_named_by_readers PROPERTIES TIMEOUT 60
                     ENVIRONMENT "ARAS_DOMAIN_ID=28")

# Shared memory of SIGKILLed participants is reclaimed when a node starts. Alone: another test's
# kill during the run would leave files this one did not expect.
add_test(NAME runtime.shared_memory_of_killed_nodes_is_reclaimed
         COMMAND ${SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/shm_cleanup_test.py
                 $<TARGET_FILE:bus_probe> $<TARGET_FILE:aras-shm-clean>)
set_tests_properties(runtime.shared_memory_of_killed_nodes_is_reclaimed PROPERTIES TIMEOUT 120
                     RUN_SERIAL TRUE ENVIRONMENT "ARAS_DOMAIN_ID=27")

add_test(NAME runtime.cli_of_every_program
         COMMAND ${SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.py
                 $<TARGET_FILE:aras-topic> $<TARGET_FILE:aras-road> $<TARGET_FILE:aras-road-node>
                 $<TARGET_FILE:aras-gateway> $<TARGET_FILE:aras-clock> $<TARGET_FILE:bus_probe>
                 $<TARGET_FILE:lockstep_rider>
                 $<TARGET_FILE:aras-cw> $<TARGET_FILE:aras-speed-alert> $<TARGET_FILE:aras-plan>)
set_tests_properties(runtime.cli_of_every_program PROPERTIES TIMEOUT 120
                     ENVIRONMENT "ARAS_DOMAIN_ID=25")
