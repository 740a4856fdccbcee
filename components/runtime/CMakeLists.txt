# The bus table, idl/bus.yaml, generated at build time into the typed topic header, the topics'
# QoS profiles and the README's table (compared with README.md by a test).
add_executable(aras-bus-codegen tools/bus_codegen.cpp)
target_link_libraries(aras-bus-codegen PRIVATE yaml-cpp aras_warnings)
set(bus_header ${CMAKE_BINARY_DIR}/generated/aras/bus/topics.hpp)
set(instances_header ${CMAKE_BINARY_DIR}/generated/aras/bus/instances.hpp)
set(fields_header ${CMAKE_BINARY_DIR}/generated/aras/bus/fields.hpp)
set(types_source ${CMAKE_BINARY_DIR}/generated/aras/bus/types.cpp)
file(GLOB idl_files CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/idl/*.idl)
add_custom_command(
  OUTPUT ${bus_header} ${instances_header} ${fields_header} ${types_source} ${ARAS_TOPIC_PROFILES}
         ${ARAS_BUS_TABLE_MARKDOWN}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/generated/aras/bus
          ${ARAS_GENERATED_CONFIG_DIR}/dds
  COMMAND aras-bus-codegen ${CMAKE_SOURCE_DIR}/idl/bus.yaml ${CMAKE_SOURCE_DIR}/idl ${bus_header}
          ${instances_header} ${fields_header} ${types_source} ${ARAS_TOPIC_PROFILES} ${ARAS_BUS_TABLE_MARKDOWN}
  DEPENDS aras-bus-codegen ${CMAKE_SOURCE_DIR}/idl/bus.yaml ${idl_files}
  COMMENT "aras-bus-codegen: bus table from idl/bus.yaml"
  VERBATIM)
install(FILES ${ARAS_TOPIC_PROFILES} DESTINATION ${ARAS_INSTALL_CONFIG_DIR}/dds)

# aras_config: YAML loading, bus table, input freshness, JSON output, install paths; no DDS, so
# component cores and tools may use it.
add_library(aras_config STATIC src/config.cpp src/bus.cpp src/clock.cpp src/health.cpp
                        src/json.cpp src/lockstep.cpp src/log.cpp src/paths.cpp src/statistics.cpp
                        src/cli.cpp src/numbers.cpp src/files.cpp ${bus_header})
target_include_directories(aras_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                              ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(aras_config PUBLIC yaml-cpp nlohmann_json::nlohmann_json PRIVATE aras_warnings)
target_compile_definitions(aras_config PRIVATE
  ARAS_SOURCE_CONFIG_DIR="${ARAS_SOURCE_CONFIG_DIR}"
  ARAS_GENERATED_CONFIG_DIR="${ARAS_GENERATED_CONFIG_DIR}")

# aras_runtime: the one library every node process links (participant, QoS, health, systemd).
add_library(aras_runtime STATIC src/participant.cpp src/endpoints.cpp src/node.cpp
                                src/simulated_time.cpp src/serialized.cpp src/sample_json.cpp
                                src/shared_memory.cpp src/security.cpp src/instance_owners.cpp
                                src/run_node.cpp
                                ${instances_header} ${fields_header} ${types_source})
target_link_libraries(aras_runtime PUBLIC aras_config aras_idl fastrtps PkgConfig::SYSTEMD
                                          Threads::Threads PRIVATE aras_warnings)

# The simulated clock's owner for runs without a simulator.
add_executable(aras-clock tools/aras_clock.cpp)
target_link_libraries(aras-clock PRIVATE aras_runtime aras_warnings)
install(TARGETS aras-clock RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# Run before each systemd service starts: shared-memory files of dead processes out of /dev/shm.
add_executable(aras-shm-clean tools/aras_shm_clean.cpp)
target_link_libraries(aras-shm-clean PRIVATE aras_runtime aras_warnings)
install(TARGETS aras-shm-clean RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
