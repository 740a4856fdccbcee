# Core: rate statistics, no DDS.
add_library(aras_topic_core STATIC src/rate_meter.cpp)
target_include_directories(aras_topic_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(aras_topic_core PRIVATE aras_warnings)

add_executable(aras-topic node/main.cpp)
target_link_libraries(aras-topic PRIVATE aras_topic_core aras_runtime)
target_link_libraries(aras-topic PRIVATE aras_warnings)
install(TARGETS aras-topic RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
