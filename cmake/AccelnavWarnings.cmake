# accelnav_warnings: an interface target every accelnav target links, so that one
# place decides the warning set (and whether warnings stop the build).
add_library(accelnav_warnings INTERFACE)
target_compile_options(accelnav_warnings INTERFACE
    -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
    -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Woverloaded-virtual
    -Wnull-dereference -Wdouble-promotion -Wformat=2 -Wimplicit-fallthrough)
if(ACCELNAV_WARNINGS_AS_ERRORS)
    target_compile_options(accelnav_warnings INTERFACE -Werror)
endif()
