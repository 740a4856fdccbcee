find_package(benchmark REQUIRED)

# A planner test binary's tests, once with Ipopt, the reference, and once more, prefixed
# "fast_solver.", with the structured interior point alone (no Ipopt fallback):
# shipped_options.hpp. TIMEOUT [s] per test.
function(aras_cw_planner_tests binary timeout)
  gtest_discover_tests(${binary} DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT ${timeout}
                       ENVIRONMENT "ARAS_CW_SOLVER=ipopt")
  gtest_discover_tests(${binary} DISCOVERY_TIMEOUT 30 TEST_PREFIX "fast_solver."
                       PROPERTIES TIMEOUT ${timeout} ENVIRONMENT "ARAS_CW_SOLVER=fast")
endfunction()


add_executable(cw_unit_tests nlp_derivatives_test.cpp kkt_factor_test.cpp planner_test.cpp
                             warning_test.cpp options_test.cpp step_test.cpp rider_states_test.cpp)
target_link_libraries(cw_unit_tests PRIVATE aras_cw_core Eigen3::Eigen PkgConfig::IPOPT
                                            GTest::gtest_main)
# The derivatives test reaches the NLP itself, a private part of the core.
target_include_directories(cw_unit_tests PRIVATE ${CMAKE_SOURCE_DIR}/components/cw/src)
target_compile_definitions(cw_unit_tests PRIVATE
  ARAS_CW_CONFIG_DIR="${ARAS_SOURCE_CONFIG_DIR}/cw")
target_link_libraries(cw_unit_tests PRIVATE aras_warnings)
aras_cw_planner_tests(cw_unit_tests 300)

# Its own binary: it replaces operator new to count the planner's allocations.
add_executable(cw_allocation_tests allocation_test.cpp)
target_link_libraries(cw_allocation_tests PRIVATE aras_cw_core GTest::gtest_main aras_warnings)
# GCC takes the replaced operator delete's free() for a mismatch with new; it is the pair's own.
target_compile_options(cw_allocation_tests PRIVATE -Wno-mismatched-new-delete)
target_compile_definitions(cw_allocation_tests PRIVATE
  ARAS_CW_CONFIG_DIR="${ARAS_SOURCE_CONFIG_DIR}/cw")
gtest_discover_tests(cw_allocation_tests DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 300)

add_executable(cw_feeder cw_feeder.cpp)
target_link_libraries(cw_feeder PRIVATE aras_cw_core aras_runtime)
target_link_libraries(cw_feeder PRIVATE aras_warnings)

add_test(NAME cw.node_warns_on_the_bus
         COMMAND ${SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/cw_node_test.py
                 $<TARGET_FILE:aras-cw> $<TARGET_FILE:cw_feeder> $<TARGET_FILE:aras-topic>
                 $<TARGET_FILE:aras-clock>)
# The warnings are judged in lockstep time; the input-loss latency on the wall clock: run alone.
set_tests_properties(cw.node_warns_on_the_bus PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE
                     ENVIRONMENT "ARAS_DOMAIN_ID=20")

# Speed, not behaviour: built with the tests, run by hand (figures in the README).
add_executable(cw_planner_benchmark planner_benchmark.cpp)
target_link_libraries(cw_planner_benchmark PRIVATE aras_cw_core benchmark::benchmark)
target_compile_definitions(cw_planner_benchmark PRIVATE
  ARAS_CW_CONFIG_DIR="${ARAS_SOURCE_CONFIG_DIR}/cw")
target_link_libraries(cw_planner_benchmark PRIVATE aras_warnings)

add_test(NAME cw.aras_plan_cli
         COMMAND ${SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/aras_plan_test.py
                 $<TARGET_FILE:aras-plan> ${ARAS_SOURCE_CONFIG_DIR}/maps/approach_curve.xodr
                 ${CMAKE_SOURCE_DIR}/tests/data/roads/esmini_tunnels.xodr)
set_tests_properties(cw.aras_plan_cli PROPERTIES TIMEOUT 120)

# Convergence over the shared roads: its own binary, so that ctest runs it beside the others.
add_executable(cw_road_sweep_tests road_sweep_test.cpp)
target_link_libraries(cw_road_sweep_tests PRIVATE aras_cw_core aras_road_core GTest::gtest_main)
target_include_directories(cw_road_sweep_tests PRIVATE ${CMAKE_SOURCE_DIR}/components/cw/tools)
target_compile_definitions(cw_road_sweep_tests PRIVATE
  ARAS_CW_CONFIG_DIR="${ARAS_SOURCE_CONFIG_DIR}/cw"
  ARAS_TEST_ROADS_DIR="${CMAKE_SOURCE_DIR}/tests/data/roads")
target_link_libraries(cw_road_sweep_tests PRIVATE aras_warnings)
aras_cw_planner_tests(cw_road_sweep_tests 600)

# The calibration across speeds, radii and entry clothoids: long, so its own binary.
add_executable(cw_calibration_tests calibration_test.cpp)
target_link_libraries(cw_calibration_tests PRIVATE aras_cw_core GTest::gtest_main)
target_compile_definitions(cw_calibration_tests PRIVATE
  ARAS_CW_CONFIG_DIR="${ARAS_SOURCE_CONFIG_DIR}/cw")
target_link_libraries(cw_calibration_tests PRIVATE aras_warnings)
aras_cw_planner_tests(cw_calibration_tests 600)

# In time on every kind of curve entry, by the evaluation's definition of the braking point;
# Ipopt, the reference, and the structured interior point alone, the shipped solver.
add_executable(cw_lead_time_tests lead_time_test.cpp)
target_link_libraries(cw_lead_time_tests PRIVATE aras_cw_core aras_eval_core GTest::gtest_main)
target_compile_definitions(cw_lead_time_tests PRIVATE
  ARAS_CW_CONFIG_DIR="${ARAS_SOURCE_CONFIG_DIR}/cw")
target_link_libraries(cw_lead_time_tests PRIVATE aras_warnings)
aras_cw_planner_tests(cw_lead_time_tests 600)
