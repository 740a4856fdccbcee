add_executable(eval_unit_tests evaluation_test.cpp)
target_link_libraries(eval_unit_tests PRIVATE aras_eval_core GTest::gtest_main aras_warnings)
gtest_discover_tests(eval_unit_tests PROPERTIES TIMEOUT 60)

# The demo ridden with the HMI off and on, recorded, evaluated: Figs. 6, 7 and 10 and the report.
add_test(NAME eval.demo_logs_give_the_figures_and_a_lower_response_with_the_hmi
         COMMAND ${SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/eval_demo_test.py
                 ${CMAKE_SOURCE_DIR}/deploy/demo.sh ${CMAKE_BINARY_DIR})
set_tests_properties(eval.demo_logs_give_the_figures_and_a_lower_response_with_the_hmi PROPERTIES
                     TIMEOUT 1200 ENVIRONMENT "ARAS_DOMAIN_ID=39")
