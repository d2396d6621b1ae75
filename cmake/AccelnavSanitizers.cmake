# ACCELNAV_SANITIZERS: a comma-separated list passed to -fsanitize (address,undefined
# or thread), applied to every target of the build tree.
set(ACCELNAV_SANITIZERS "" CACHE STRING "Sanitizers for the whole build, e.g. address,undefined")
if(ACCELNAV_SANITIZERS)
    add_compile_options(-fsanitize=${ACCELNAV_SANITIZERS} -fno-omit-frame-pointer -fno-sanitize-recover=all)
    add_link_options(-fsanitize=${ACCELNAV_SANITIZERS})
endif()
