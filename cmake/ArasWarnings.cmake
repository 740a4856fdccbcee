# Warnings as errors on project code only: every project target links aras_warnings; generated
# IDL code and third-party headers are exempt (included as SYSTEM or built in targets that do not
# link it).
add_library(aras_warnings INTERFACE)
target_compile_options(aras_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Werror)
