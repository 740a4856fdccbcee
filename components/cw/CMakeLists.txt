# Core: OCP, Ipopt solver, warning logic, the planning step, options. No DDS.
add_library(aras_cw_core STATIC src/ocp.cpp src/stage_derivatives.cpp src/preview_nlp.cpp
                               src/structured_ipm.cpp src/kkt_block_factor.cpp
                               src/symmetric_indefinite.cpp src/ocp_solver.cpp
                               src/preview_planner.cpp
                               src/curve_warning.cpp
                               src/curve_warning_function.cpp src/options.cpp
                               src/own_stack_worker.cpp)
target_include_directories(aras_cw_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                        PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(aras_cw_core PUBLIC aras_config aras_vehicle aras_warning_filter
                                   PRIVATE Eigen3::Eigen PkgConfig::IPOPT Threads::Threads)
target_link_libraries(aras_cw_core PRIVATE aras_warnings)

# The node: IDL <-> core conversion and wiring only.
add_executable(aras-cw node/main.cpp)
target_link_libraries(aras-cw PRIVATE aras_cw_core aras_runtime aras_warning_node)
target_link_libraries(aras-cw PRIVATE aras_warnings)
install(TARGETS aras-cw RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The offline planner on OpenDRIVE roads.
add_executable(aras-plan tools/aras_plan.cpp)
target_link_libraries(aras-plan PRIVATE aras_cw_core aras_road_core aras_config)
target_link_libraries(aras-plan PRIVATE aras_warnings)
install(TARGETS aras-plan RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
