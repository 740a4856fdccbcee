# aras_config: YAML loading, bus table, input freshness, JSON output, install paths; no DDS, so
# component cores and tools may use it.
add_library(aras_config STATIC src/config.cpp src/bus.cpp src/clock.cpp src/health.cpp
                        src/json_writer.cpp src/paths.cpp src/statistics.cpp)
target_include_directories(aras_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(aras_config PUBLIC yaml-cpp)
target_compile_definitions(aras_config PRIVATE
  ARAS_INSTALLED_CONFIG_DIR="${CMAKE_INSTALL_FULL_SYSCONFDIR}/aras"
  ARAS_SOURCE_CONFIG_DIR="${ARAS_SOURCE_CONFIG_DIR}")
target_link_libraries(aras_config PRIVATE aras_warnings)

# aras_runtime: the one library every node process links (participant, QoS, health, systemd).
add_library(aras_runtime STATIC src/node.cpp)
target_link_libraries(aras_runtime PUBLIC aras_config aras_idl fastrtps PkgConfig::SYSTEMD
                                          Threads::Threads)
target_link_libraries(aras_runtime PRIVATE aras_warnings)
