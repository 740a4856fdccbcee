# Core: DBC parser, bit-exact signal codec, E2E protection, candump format. No DDS.
add_library(aras_gateway_core STATIC src/dbc.cpp src/signal_codec.cpp src/e2e.cpp src/candump.cpp)
target_include_directories(aras_gateway_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
aras_project_warnings(aras_gateway_core)
