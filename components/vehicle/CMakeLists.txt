# The motorcycle: its parameters (from a config section) and the rolling-wheel model of the paper,
# for the planner, the ride simulator and fusion. No DDS.
add_library(aras_vehicle STATIC src/vehicle_model.cpp src/options.cpp)
target_include_directories(aras_vehicle PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(aras_vehicle PUBLIC aras_config PRIVATE aras_warnings)
