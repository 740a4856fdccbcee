
# Core: OpenDRIVE parser, exact geometry, lanes, road ahead, map matching, GNSS projection, the
# road ahead's options. No DDS.
add_library(aras_road_core STATIC src/fresnel.cpp src/parser.cpp src/geometry.cpp
                                  src/road_ahead.cpp src/map_matcher.cpp src/geo_projection.cpp
                                  src/options.cpp)
target_include_directories(aras_road_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(aras_road_core PUBLIC aras_config PRIVATE PkgConfig::PUGIXML PkgConfig::PROJ)
target_link_libraries(aras_road_core PRIVATE aras_warnings)

add_executable(aras-road tools/aras_road.cpp)
target_link_libraries(aras-road PRIVATE aras_road_core)
target_link_libraries(aras-road PRIVATE aras_warnings)
install(TARGETS aras-road RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The node: map matching and road ahead on the bus.
add_executable(aras-road-node node/main.cpp)
target_link_libraries(aras-road-node PRIVATE aras_road_core aras_runtime)
target_link_libraries(aras-road-node PRIVATE aras_warnings)
install(TARGETS aras-road-node RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
