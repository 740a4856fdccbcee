# The IDL files are the single source of truth for the bus types: fastddsgen 2.3 turns them into
# C++ types, PubSubTypes and TypeObjects (for the topic tool's introspection) inside the build tree
# at build time.
find_program(FASTDDSGEN fastddsgen REQUIRED)

function(aras_add_idl_library target idl_dir)
  file(GLOB idl_files CONFIGURE_DEPENDS ${idl_dir}/*.idl)
  set(out_dir ${CMAKE_CURRENT_BINARY_DIR}/generated/aras/msg)
  set(sources)
  set(register_calls)
  set(includes)
  foreach(idl ${idl_files})
    get_filename_component(name ${idl} NAME_WE)
    list(APPEND sources ${out_dir}/${name}.cxx ${out_dir}/${name}PubSubTypes.cxx
         ${out_dir}/${name}TypeObject.cxx)
    string(APPEND includes "#include \"${name}TypeObject.h\"\n")
    string(APPEND register_calls "  register${name}Types();\n")
  endforeach()
  # One call (idempotent, thread-safe) that registers every IDL file's TypeObjects: for
  # introspection by name, and before any participant exists (see create_participant).
  file(WRITE ${out_dir}/register_all_types.hpp
       "#pragma once\nnamespace aras::msg {\nvoid register_all_types();\n}\n")
  file(WRITE ${out_dir}/register_all_types.cxx
       "#include \"register_all_types.hpp\"\n#include <mutex>\n${includes}\nnamespace aras::msg {\n"
       "void register_all_types() {\n  static std::once_flag once;\n"
       "  std::call_once(once, [] {\n${register_calls}  });\n}\n}  // namespace aras::msg\n")
  list(APPEND sources ${out_dir}/register_all_types.cxx)
  set(generated ${sources})
  list(REMOVE_ITEM generated ${out_dir}/register_all_types.cxx)
  add_custom_command(
    OUTPUT ${generated}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${out_dir}
    COMMAND ${FASTDDSGEN} -cs -typeobject -replace -d ${out_dir} -I ${idl_dir} ${idl_files}
    DEPENDS ${idl_files}
    COMMENT "fastddsgen: generating bus types from ${idl_dir}"
    VERBATIM)
  add_library(${target} STATIC ${sources})
  # Generated headers include each other by bare name, users include <aras/msg/x.h>.
  target_include_directories(${target} SYSTEM PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/generated
                                                     ${out_dir})
  target_link_libraries(${target} PUBLIC fastrtps fastcdr)
  target_compile_options(${target} PRIVATE -w)
endfunction()
