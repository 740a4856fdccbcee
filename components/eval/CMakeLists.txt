# Core: warning episodes, curves judged against the truth, the rider's response per HMI setup,
# solver figures, and the report and tables as text. No DDS, no IDL types.
add_library(aras_eval_core STATIC src/evaluation.cpp src/options.cpp src/report.cpp)
target_include_directories(aras_eval_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(aras_eval_core PUBLIC aras_cw_core aras_hmi_core aras_config)
target_link_libraries(aras_eval_core PRIVATE aras_warnings)

# The tool: recordings in (aras_mcap, the generated types), files out, figures by the script.
add_executable(aras-eval tool/main.cpp tool/ride_log.cpp)
include(GNUInstallDirs)
target_compile_definitions(aras-eval PRIVATE
  ARAS_EVAL_PLOT_SOURCE="${CMAKE_CURRENT_SOURCE_DIR}/plot/aras_eval_plot.py")
target_link_libraries(aras-eval PRIVATE aras_eval_core aras_mcap aras_idl aras_config)
target_link_libraries(aras-eval PRIVATE aras_warnings)
install(TARGETS aras-eval RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(PROGRAMS plot/aras_eval_plot.py DESTINATION share/aras)  # where aras-eval looks
