# libFuzzer targets need clang (Debian clang-14, libclang-rt-14-dev) while the project builds with
# g++, so a fuzzer is one clang++-14 command over the sources of the core targets it exercises:
# its source list is the cores' own (no copy to drift), and IMPLICIT_DEPENDS rescans their
# headers so that a header change rebuilds it.
find_program(CLANGXX_14 clang++-14)

# aras_add_fuzzer(NAME HARNESS file CORES target... [DEFINES d...] [LIBS flag...])
function(aras_add_fuzzer name)
  cmake_parse_arguments(FUZZ "" "HARNESS" "CORES;DEFINES;LIBS" ${ARGN})
  set(sources ${FUZZ_HARNESS})
  # Generated headers (the bus table) come from the cores' own build: built first.
  set(flags -I${CMAKE_BINARY_DIR}/generated)
  foreach(core ${FUZZ_CORES})
    get_target_property(core_dir ${core} SOURCE_DIR)
    get_target_property(core_sources ${core} SOURCES)
    list(FILTER core_sources INCLUDE REGEX "\\.cpp$")
    foreach(source ${core_sources})
      cmake_path(ABSOLUTE_PATH source BASE_DIRECTORY ${core_dir})
      list(APPEND sources ${source})
    endforeach()
    list(APPEND flags -I${core_dir}/include)
    get_target_property(definitions ${core} COMPILE_DEFINITIONS)
    if(definitions)
      list(TRANSFORM definitions PREPEND -D)
      list(APPEND flags ${definitions})
    endif()
  endforeach()
  list(TRANSFORM FUZZ_DEFINES PREPEND -D)
  set(output ${CMAKE_CURRENT_BINARY_DIR}/${name})
  add_custom_command(
    OUTPUT ${output}
    COMMAND ${CLANGXX_14} -std=c++17 -g -O1 -fsanitize=fuzzer,address,undefined
            -fno-sanitize-recover=undefined ${flags} ${FUZZ_DEFINES} ${sources} ${FUZZ_LIBS}
            -o ${output}
    DEPENDS ${sources}
    IMPLICIT_DEPENDS CXX ${sources}
    COMMENT "clang++-14: libFuzzer target ${name}"
    VERBATIM)
  add_custom_target(${name}_target ALL DEPENDS ${output})
  add_dependencies(${name}_target ${FUZZ_CORES})
endfunction()
