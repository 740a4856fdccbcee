# Core: the plant (tyres, roll, drivetrain), the riders, the ridden lane, the emulated sensors on
# CAN, scenarios and the simulation loop. No DDS.
add_library(aras_ridesim_core STATIC src/tyre.cpp src/plant.cpp src/route.cpp src/rider.cpp
                                     src/steering.cpp src/sensors.cpp src/scenario.cpp
                                     src/simulation.cpp src/truth.cpp)
target_include_directories(aras_ridesim_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(aras_ridesim_core PUBLIC aras_config aras_vehicle aras_road_core
                                               aras_gateway_core Eigen3::Eigen)
target_link_libraries(aras_ridesim_core PRIVATE aras_warnings)

# The node: the clock, the CAN backend or candump file, the truth's IDL type. Wiring only.
add_executable(aras-ridesim node/main.cpp)
target_link_libraries(aras-ridesim PRIVATE aras_ridesim_core aras_runtime)
target_link_libraries(aras-ridesim PRIVATE aras_warnings)
install(TARGETS aras-ridesim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
