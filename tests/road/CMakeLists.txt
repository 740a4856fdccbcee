add_executable(road_unit_tests geometry_test.cpp map_test.cpp matching_test.cpp)
target_link_libraries(road_unit_tests PRIVATE aras_road_core GTest::gtest_main)
target_compile_definitions(road_unit_tests PRIVATE
  ARAS_TEST_ROADS_DIR="${CMAKE_SOURCE_DIR}/tests/data/roads")
aras_project_warnings(road_unit_tests)
gtest_discover_tests(road_unit_tests PROPERTIES TIMEOUT 120)

add_test(NAME road.aras_road_cli
         COMMAND ${SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/aras_road_test.py
                 $<TARGET_FILE:aras-road> ${CMAKE_SOURCE_DIR}/tests/data/roads)
set_tests_properties(road.aras_road_cli PROPERTIES TIMEOUT 60)

add_executable(state_feeder state_feeder.cpp)
target_link_libraries(state_feeder PRIVATE aras_runtime)
aras_project_warnings(state_feeder)

add_test(NAME road.node_and_chain_to_warning
         COMMAND ${SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/road_node_test.py
                 $<TARGET_FILE:aras-road-node> $<TARGET_FILE:aras-cw> $<TARGET_FILE:state_feeder>
                 $<TARGET_FILE:aras-topic>)
set_tests_properties(road.node_and_chain_to_warning PROPERTIES TIMEOUT 120 RUN_SERIAL TRUE
                     ENVIRONMENT "ARAS_DOMAIN_ID=22")
