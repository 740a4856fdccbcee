find_package(benchmark REQUIRED)

add_executable(cw_unit_tests model_test.cpp planner_test.cpp warning_test.cpp options_test.cpp)
target_link_libraries(cw_unit_tests PRIVATE aras_cw_core Eigen3::Eigen PkgConfig::IPOPT
                                            GTest::gtest_main)
# The model test reaches the NLP itself, a private part of the core.
target_include_directories(cw_unit_tests PRIVATE ${CMAKE_SOURCE_DIR}/components/cw/src)
target_compile_definitions(cw_unit_tests PRIVATE
  ARAS_CW_CONFIG_DIR="${ARAS_SOURCE_CONFIG_DIR}/cw")
aras_project_warnings(cw_unit_tests)
gtest_discover_tests(cw_unit_tests DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 300)
