include(GoogleTest)
find_program(SYSTEM_PYTHON /usr/bin/python3 NO_DEFAULT_PATH REQUIRED)
# The wall-clock curve-warning chain's programs and configuration, as the tests that start it
# process by process take them: simulator, gateway, fusion, road, cw, hmi, aras-topic, config/.
set(ARAS_CURVE_WARNING_CHAIN
    $<TARGET_FILE:aras-ridesim> $<TARGET_FILE:aras-gateway> $<TARGET_FILE:aras-fusion>
    $<TARGET_FILE:aras-road-node> $<TARGET_FILE:aras-cw> $<TARGET_FILE:aras-hmi>
    $<TARGET_FILE:aras-topic> ${ARAS_SOURCE_CONFIG_DIR})

add_subdirectory(runtime)
add_subdirectory(topic)
add_subdirectory(warning)
add_subdirectory(vehicle)
add_subdirectory(road)
add_subdirectory(cw)
add_subdirectory(gateway)
add_subdirectory(speed_alert)
add_subdirectory(ridesim)
add_subdirectory(fusion)
add_subdirectory(hmi)
add_subdirectory(fcw)
add_subdirectory(launch)
add_subdirectory(monitor)
add_subdirectory(mcap)
add_subdirectory(record)
add_subdirectory(replay)
add_subdirectory(eval)
add_subdirectory(deploy)

# The build's own hygiene: formatting, and a package list complete for a bare machine.
add_test(NAME style.clang_format COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/style/check_format.sh)
add_test(NAME packaging.packages_cover_what_the_build_uses
         COMMAND ${SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/packaging/packages_test.py
                 ${CMAKE_SOURCE_DIR}/deploy/aras ${CMAKE_BINARY_DIR})
set_tests_properties(packaging.packages_cover_what_the_build_uses PROPERTIES TIMEOUT 120)

# The Debian package, built, inspected, installed into a fresh root and one node run from it.
add_test(NAME packaging.debian_package_installs_and_runs
         COMMAND ${SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/packaging/debian_package_test.py
                 ${CMAKE_BINARY_DIR}/CPackConfig.cmake)
set_tests_properties(packaging.debian_package_installs_and_runs PROPERTIES TIMEOUT 600
                     ENVIRONMENT "ARAS_DOMAIN_ID=40")
