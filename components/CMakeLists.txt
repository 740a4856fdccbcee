add_subdirectory(runtime)
add_subdirectory(topic)
add_subdirectory(road)
add_subdirectory(cw)
