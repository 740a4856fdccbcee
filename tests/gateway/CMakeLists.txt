add_executable(gateway_unit_tests dbc_codec_test.cpp mapping_test.cpp gateway_test.cpp)
target_link_libraries(gateway_unit_tests PRIVATE aras_gateway_core GTest::gtest_main)
target_compile_definitions(gateway_unit_tests PRIVATE
  ARAS_CAN_CONFIG_DIR="${ARAS_SOURCE_CONFIG_DIR}/can"
  ARAS_TEST_GATEWAY_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(gateway_unit_tests PRIVATE aras_warnings)
gtest_discover_tests(gateway_unit_tests)

# Independent implementations as separate processes: canmatrix encodes, python-can sends over
# udp_multicast; the gateway decodes.
add_test(NAME gateway.cross_check_canmatrix_and_python_can
         COMMAND ${SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/cross_check_test.py
                 $<TARGET_FILE:aras-gateway> ${ARAS_SOURCE_CONFIG_DIR}/can/motorcycle.dbc)
set_tests_properties(gateway.cross_check_canmatrix_and_python_can PROPERTIES TIMEOUT 120
                     RUN_SERIAL TRUE)

# SocketCAN: the vehicle path. Where the kernel has no CAN support the backend must say so in
# one line; the test then skips with that reason (ctest reports it as skipped).
add_test(NAME gateway.socketcan_backend
         COMMAND sh -c "out=$('$<TARGET_FILE:aras-gateway>' --decode --dbc '${ARAS_SOURCE_CONFIG_DIR}/can/motorcycle.dbc' --can socketcan:vcan0 --timeout 1 2>&1); code=$?; echo \"$out\"; case \"$out\" in *EAFNOSUPPORT*) echo 'SKIP: no SocketCAN in this kernel'; exit 77;; esac; case \"$out\" in *'no such CAN interface'*) echo 'SKIP: no vcan0 interface'; exit 77;; esac; [ $code -eq 1 ]")
set_tests_properties(gateway.socketcan_backend PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 30)

# SocketCAN on a real kernel: Debian's own (deploy/aras fetches it into test-kernel/) under qemu,
# the gateway on a vcan0 there: decoding, kernel filters, transmissions, error frames. About 15 s;
# skips with one line where qemu or the kernel is missing.
add_test(NAME gateway.socketcan_on_debians_kernel
         COMMAND ${SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/socketcan_kernel_test.py
                 ${CMAKE_BINARY_DIR}/test-kernel $<TARGET_FILE:aras-gateway>
                 $<TARGET_FILE:aras-hmi> $<TARGET_FILE:aras-topic> ${ARAS_SOURCE_CONFIG_DIR}
                 ${ARAS_GENERATED_CONFIG_DIR})
set_tests_properties(gateway.socketcan_on_debians_kernel PROPERTIES SKIP_RETURN_CODE 77
                     TIMEOUT 900)

if(CLANGXX_14)
  aras_add_fuzzer(fuzz_can_decoder HARNESS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_can_decoder.cpp
                  CORES aras_gateway_core aras_config
                  DEFINES ARAS_CAN_DBC="${ARAS_SOURCE_CONFIG_DIR}/can/motorcycle.dbc"
                  LIBS -lyaml-cpp)
  set(can_corpus ${CMAKE_CURRENT_BINARY_DIR}/fuzz_can_corpus)
  add_test(NAME gateway.fuzz_can_decoder
           COMMAND sh -c "mkdir -p '${can_corpus}' && printf '(1.0) can0 100#FDBC93238CB40093\\n(2.0) can0 18FF00E5##1AABB\\n' > '${can_corpus}/seed.log' && cp '${ARAS_SOURCE_CONFIG_DIR}/can/motorcycle.dbc' '${can_corpus}/' && '${CMAKE_CURRENT_BINARY_DIR}/fuzz_can_decoder' -max_total_time=45 -max_len=8192 -timeout=10 -seed=1 '${can_corpus}'")
  set_tests_properties(gateway.fuzz_can_decoder PROPERTIES TIMEOUT 180)
endif()

# The node between python-can and DDS, both ways, with the cw node as a real warning source.
add_test(NAME gateway.node_between_python_can_and_dds
         COMMAND ${SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/gateway_node_test.py
                 $<TARGET_FILE:aras-gateway> $<TARGET_FILE:aras-topic> $<TARGET_FILE:aras-cw>
                 ${ARAS_SOURCE_CONFIG_DIR}/can/motorcycle.dbc)
set_tests_properties(gateway.node_between_python_can_and_dds PROPERTIES TIMEOUT 120 RUN_SERIAL TRUE
                     ENVIRONMENT "ARAS_DOMAIN_ID=23")

# Cost per frame of the gateway core (a measurement, not a test).
find_package(benchmark REQUIRED)
add_executable(gateway_benchmark gateway_benchmark.cpp)
target_link_libraries(gateway_benchmark PRIVATE aras_gateway_core benchmark::benchmark aras_warnings)
target_compile_definitions(gateway_benchmark PRIVATE ARAS_CAN_CONFIG_DIR="${ARAS_SOURCE_CONFIG_DIR}/can")
