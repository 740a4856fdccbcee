# Core: DBC parser, bit-exact signal codec, E2E protection, candump format, CAN backends, the
# mapping to bus fields by IDL name, the receive and transmit paths. No DDS.
add_library(aras_gateway_core STATIC src/dbc.cpp src/signal_codec.cpp src/e2e.cpp src/candump.cpp
                                     src/can_bus.cpp src/mapping.cpp src/frame_check.cpp src/message_encoder.cpp
                                     src/gateway.cpp)
target_include_directories(aras_gateway_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(aras_gateway_core PUBLIC aras_config Threads::Threads)
target_link_libraries(aras_gateway_core PRIVATE aras_warnings)
target_compile_definitions(aras_gateway_core PRIVATE MSGPACK_NO_BOOST)

# The node (and its --decode bench mode): IDL <-> field-name conversion and wiring only.
add_executable(aras-gateway node/main.cpp node/decode.cpp)
target_link_libraries(aras-gateway PRIVATE aras_gateway_core aras_runtime)
target_link_libraries(aras-gateway PRIVATE aras_warnings)
install(TARGETS aras-gateway RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
