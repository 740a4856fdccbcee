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
