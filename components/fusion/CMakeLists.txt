# Core: the estimator (an extended Kalman filter with Eigen) and its options. No DDS.
add_library(aras_fusion_core STATIC src/estimator.cpp src/options.cpp)
target_include_directories(aras_fusion_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(aras_fusion_core PUBLIC aras_config aras_vehicle aras_road_core
                                              Eigen3::Eigen)
target_link_libraries(aras_fusion_core PRIVATE aras_warnings)

# The node: IDL <-> core conversion and wiring only.
add_executable(aras-fusion node/main.cpp)
target_link_libraries(aras-fusion PRIVATE aras_fusion_core aras_runtime aras_warnings)
install(TARGETS aras-fusion RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
