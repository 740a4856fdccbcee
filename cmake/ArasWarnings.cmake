# Warnings as errors on project code only: generated IDL code and third-party headers are exempt
# (they are included as SYSTEM or built in targets that do not call this).
function(aras_project_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Werror)
endfunction()
