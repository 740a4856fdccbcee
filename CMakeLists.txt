cmake_minimum_required(VERSION 3.25)
project(aras VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(ARAS_BUILD_TESTS "Build the unit, process and fuzz tests and the benchmarks" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(ArasWarnings)
include(ArasIdl)
include(GNUInstallDirs)

find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(SYSTEMD REQUIRED IMPORTED_TARGET libsystemd)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET GLOBAL ipopt)
pkg_check_modules(PUGIXML REQUIRED IMPORTED_TARGET GLOBAL pugixml)
pkg_check_modules(PROJ REQUIRED IMPORTED_TARGET GLOBAL proj)
find_package(Eigen3 REQUIRED NO_MODULE)

# Where installed and build-tree binaries find config/ (DDS profiles, YAML) by default.
set(ARAS_SOURCE_CONFIG_DIR ${CMAKE_CURRENT_SOURCE_DIR}/config)
# Where build-tree binaries find the configuration the build generates (the topics' QoS).
set(ARAS_GENERATED_CONFIG_DIR ${CMAKE_BINARY_DIR}/config)
# Generated from idl/bus.yaml (components/runtime): the topics' QoS profiles, the README's table.
set(ARAS_TOPIC_PROFILES ${ARAS_GENERATED_CONFIG_DIR}/dds/aras_topics.xml)
set(ARAS_BUS_TABLE_MARKDOWN ${CMAKE_BINARY_DIR}/bus_table.md)

# Where config/ is installed: decided when installing, so that any prefix (`cmake --install
# --prefix P`, CPack's /usr) puts it where the installed binaries look (runtime/src/paths.cpp):
# /etc/aras for /usr (GNUInstallDirs' rule), else P/etc/aras. Install rules name it relative to
# the prefix (${ARAS_INSTALL_CONFIG_DIR}), install code as an absolute path (ARAS_CONFIG_PATH).
install(CODE [[
  if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
    set(ARAS_INSTALL_CONFIG_DIR "../etc/aras")
    set(ARAS_CONFIG_PATH "/etc/aras")
  else()
    set(ARAS_INSTALL_CONFIG_DIR "etc/aras")
    set(ARAS_CONFIG_PATH "${CMAKE_INSTALL_PREFIX}/etc/aras")
  endif()
]])
set(ARAS_INSTALL_CONFIG_DIR "\${ARAS_INSTALL_CONFIG_DIR}")

aras_add_idl_library(aras_idl ${CMAKE_CURRENT_SOURCE_DIR}/idl)

add_subdirectory(components)
add_subdirectory(gateway)
add_subdirectory(deploy/systemd)
if(ARAS_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(ArasFuzz)
  add_subdirectory(tests)
endif()

install(DIRECTORY config/ DESTINATION ${ARAS_INSTALL_CONFIG_DIR})
include(ArasPackage)
