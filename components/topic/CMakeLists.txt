# Core: rate statistics, no DDS.
add_library(aras_topic_core STATIC src/rate_meter.cpp)
target_include_directories(aras_topic_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
aras_project_warnings(aras_topic_core)

add_executable(aras-topic node/main.cpp node/dynamic_json.cpp)
target_link_libraries(aras-topic PRIVATE aras_topic_core aras_runtime)
aras_project_warnings(aras-topic)
install(TARGETS aras-topic RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
