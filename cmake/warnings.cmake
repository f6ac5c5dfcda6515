add_library(ergopop_warnings INTERFACE)
target_compile_options(ergopop_warnings INTERFACE -Wall -Wextra -Wpedantic)

# Warnings as errors: ON in the CI presets (CMakePresets.json), OFF by default so that a newer compiler's new
# warning does not stop a user's build.
option(ERGOPOP_WERROR "Treat compiler warnings as errors (-Werror) in the project's own targets" OFF)
if(ERGOPOP_WERROR)
  target_compile_options(ergopop_warnings INTERFACE -Werror)
endif()

if(ERGOPOP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
