# The estimator against the ride simulator's truth: the simulator's frames through the gateway
# core into the estimator, in one process.
add_executable(fusion_unit_tests accuracy_test.cpp robustness_test.cpp)
target_link_libraries(fusion_unit_tests PRIVATE aras_fusion_core aras_ridesim_core
                                                GTest::gtest_main aras_warnings)
target_include_directories(fusion_unit_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests/gateway)
target_compile_definitions(fusion_unit_tests PRIVATE
  ARAS_CAN_CONFIG_DIR="${ARAS_SOURCE_CONFIG_DIR}/can"
  ARAS_SCENARIOS_DIR="${ARAS_SOURCE_CONFIG_DIR}/scenarios"
  ARAS_RIDESIM_CONFIG_DIR="${ARAS_SOURCE_CONFIG_DIR}/ridesim"
  ARAS_FUSION_CONFIG="${ARAS_SOURCE_CONFIG_DIR}/fusion/fusion.yaml")
gtest_discover_tests(fusion_unit_tests PROPERTIES TIMEOUT 300)

# The node between the simulator's gateway and the planner, in lockstep, simulated and wall time.
add_test(NAME fusion.node_warns_where_the_truth_does
         COMMAND ${SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/fusion_node_test.py
                 $<TARGET_FILE:aras-ridesim> $<TARGET_FILE:aras-gateway> $<TARGET_FILE:aras-fusion>
                 $<TARGET_FILE:aras-road-node> $<TARGET_FILE:aras-cw> $<TARGET_FILE:aras-topic>
                 ${ARAS_SOURCE_CONFIG_DIR})
set_tests_properties(fusion.node_warns_where_the_truth_does PROPERTIES TIMEOUT 900
                     ENVIRONMENT "ARAS_DOMAIN_ID=32")
