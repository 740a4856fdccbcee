include(GoogleTest)
find_program(SYSTEM_PYTHON /usr/bin/python3 NO_DEFAULT_PATH REQUIRED)

add_subdirectory(runtime)
add_subdirectory(topic)
add_subdirectory(road)
add_subdirectory(cw)
add_subdirectory(gateway)
