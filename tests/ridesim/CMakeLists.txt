add_executable(ridesim_unit_tests plant_test.cpp sensors_test.cpp rider_test.cpp)
target_link_libraries(ridesim_unit_tests PRIVATE aras_ridesim_core GTest::gtest_main)
target_include_directories(ridesim_unit_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests/gateway)
target_compile_definitions(ridesim_unit_tests PRIVATE
  ARAS_CAN_CONFIG_DIR="${ARAS_SOURCE_CONFIG_DIR}/can")
target_link_libraries(ridesim_unit_tests PRIVATE aras_warnings)
gtest_discover_tests(ridesim_unit_tests PROPERTIES TIMEOUT 120)

add_test(NAME ridesim.node_rides_deterministically_onto_can
         COMMAND ${SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/ridesim_node_test.py
                 $<TARGET_FILE:aras-ridesim> $<TARGET_FILE:aras-gateway> $<TARGET_FILE:aras-topic>
                 ${ARAS_SOURCE_CONFIG_DIR})
set_tests_properties(ridesim.node_rides_deterministically_onto_can PROPERTIES TIMEOUT 300
                     ENVIRONMENT "ARAS_DOMAIN_ID=31")
