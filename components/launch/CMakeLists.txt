# Core: the launch file (processes, order, readiness, output, variables). No DDS.
add_library(aras_launch_core STATIC src/launch_file.cpp src/systemd_units.cpp)
target_include_directories(aras_launch_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(aras_launch_core PUBLIC aras_config)
target_link_libraries(aras_launch_core PRIVATE aras_warnings)

# The launcher: fork/exec, sd_notify or health readiness, signals, the end-of-run summary.
# Readiness by health reads aras/health (tools/health_watch.cpp): the tool joins the bus.
add_executable(aras-launch tools/aras_launch.cpp tools/health_watch.cpp)
target_link_libraries(aras-launch PRIVATE aras_launch_core aras_config aras_runtime)
target_link_libraries(aras-launch PRIVATE aras_warnings)
install(TARGETS aras-launch RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
