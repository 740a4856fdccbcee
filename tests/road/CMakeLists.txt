add_executable(road_unit_tests geometry_test.cpp map_test.cpp matching_test.cpp options_test.cpp)
target_link_libraries(road_unit_tests PRIVATE aras_road_core GTest::gtest_main)
target_compile_definitions(road_unit_tests PRIVATE
  ARAS_TEST_ROADS_DIR="${CMAKE_SOURCE_DIR}/tests/data/roads"
  ARAS_MAPS_DIR="${ARAS_SOURCE_CONFIG_DIR}/maps"
  ARAS_ROAD_CONFIG_DIR="${ARAS_SOURCE_CONFIG_DIR}/road")
target_link_libraries(road_unit_tests PRIVATE aras_warnings)
gtest_discover_tests(road_unit_tests PROPERTIES TIMEOUT 120)

add_test(NAME road.aras_road_cli
         COMMAND ${SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/aras_road_test.py
                 $<TARGET_FILE:aras-road> ${CMAKE_SOURCE_DIR}/tests/data/roads)
set_tests_properties(road.aras_road_cli PROPERTIES TIMEOUT 60)

add_test(NAME road.node_and_chain_to_warning
         COMMAND ${SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/road_node_test.py
                 $<TARGET_FILE:aras-road-node> $<TARGET_FILE:aras-cw> $<TARGET_FILE:lockstep_rider>
                 $<TARGET_FILE:aras-topic>)
set_tests_properties(road.node_and_chain_to_warning PROPERTIES TIMEOUT 120 RUN_SERIAL TRUE
                     ENVIRONMENT "ARAS_DOMAIN_ID=22")

# Fuzzing the parser and the evaluation behind it for a bounded time, the shared roads as seeds.
if(CLANGXX_14)
  aras_add_fuzzer(fuzz_opendrive HARNESS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_opendrive.cpp
                  CORES aras_road_core aras_config
                  LIBS ${PUGIXML_LINK_LIBRARIES} ${PROJ_LINK_LIBRARIES} -lyaml-cpp)
  set(corpus ${CMAKE_CURRENT_BINARY_DIR}/fuzz_corpus)
  add_test(NAME road.fuzz_opendrive_parser
           COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=1 ARAS_LOG_LEVEL=error
                   sh -c "mkdir -p '${corpus}' && cp ${CMAKE_SOURCE_DIR}/tests/data/roads/esmini_*.xodr ${CMAKE_SOURCE_DIR}/tests/data/roads/maliput_*.xodr ${CMAKE_SOURCE_DIR}/config/maps/*.xodr '${corpus}/' && '${CMAKE_CURRENT_BINARY_DIR}/fuzz_opendrive' -max_total_time=60 -max_len=16384 -timeout=10 -rss_limit_mb=2048 -seed=1 '${corpus}'")
  set_tests_properties(road.fuzz_opendrive_parser PROPERTIES TIMEOUT 180)
else()
  message(WARNING "clang++-14 not found: the fuzz tests are not built (deploy/aras setup installs it)")
endif()
