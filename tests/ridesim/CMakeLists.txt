add_executable(ridesim_unit_tests plant_test.cpp sensors_test.cpp rider_test.cpp
                                  scenarios_test.cpp)
target_link_libraries(ridesim_unit_tests PRIVATE aras_ridesim_core GTest::gtest_main)
target_include_directories(ridesim_unit_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests/gateway)
target_compile_definitions(ridesim_unit_tests PRIVATE
  ARAS_CAN_CONFIG_DIR="${ARAS_SOURCE_CONFIG_DIR}/can"
  ARAS_SCENARIOS_DIR="${ARAS_SOURCE_CONFIG_DIR}/scenarios"
  ARAS_RIDESIM_CONFIG_DIR="${ARAS_SOURCE_CONFIG_DIR}/ridesim")
target_link_libraries(ridesim_unit_tests PRIVATE aras_warnings)
gtest_discover_tests(ridesim_unit_tests PROPERTIES TIMEOUT 120)

add_test(NAME ridesim.node_rides_deterministically_onto_can
         COMMAND ${SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/ridesim_node_test.py
                 $<TARGET_FILE:aras-ridesim> $<TARGET_FILE:aras-gateway> $<TARGET_FILE:aras-topic>
                 ${ARAS_SOURCE_CONFIG_DIR})
set_tests_properties(ridesim.node_rides_deterministically_onto_can PROPERTIES TIMEOUT 300
                     ENVIRONMENT "ARAS_DOMAIN_ID=31")

# The simulator's speed alone (a measurement, not a test).
find_package(benchmark REQUIRED)
add_executable(ridesim_benchmark ridesim_benchmark.cpp)
target_link_libraries(ridesim_benchmark PRIVATE aras_ridesim_core benchmark::benchmark
                                                aras_warnings)
target_include_directories(ridesim_benchmark PRIVATE ${CMAKE_SOURCE_DIR}/tests/gateway)
target_compile_definitions(ridesim_benchmark PRIVATE
  ARAS_CAN_CONFIG_DIR="${ARAS_SOURCE_CONFIG_DIR}/can")
