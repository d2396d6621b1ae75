# accelnav_add_man_page(<target> INCLUDE <file.h2m> [ENVIRONMENT <VAR=value>...])
# Generates <target>.1 (and .1.gz) in the current build directory from the program's own
# --help and --version with help2man, and installs the .gz to share/man/man1. The include
# file gives the NAME line (`--name=` on its first lines) and the sections --help lacks.
find_program(ACCELNAV_HELP2MAN help2man)
find_program(ACCELNAV_GZIP gzip)
if(NOT ACCELNAV_HELP2MAN OR NOT ACCELNAV_GZIP)
    message(FATAL_ERROR "help2man and gzip make the manual pages: install them (.ci/install-deps)")
endif()
set(ACCELNAV_MAN_PAGE_SCRIPT "${CMAKE_CURRENT_LIST_DIR}/accelnav_make_man_page.cmake")

function(accelnav_add_man_page target)
    cmake_parse_arguments(ARG "" "INCLUDE" "ENVIRONMENT" ${ARGN})
    set(page "${CMAKE_CURRENT_BINARY_DIR}/${target}.1")
    add_custom_command(
        OUTPUT "${page}" "${page}.gz"
        COMMAND ${CMAKE_COMMAND} -E env ${ARG_ENVIRONMENT}
            ${CMAKE_COMMAND}
            -DHELP2MAN=${ACCELNAV_HELP2MAN} -DGZIP=${ACCELNAV_GZIP}
            -DPROGRAM=$<TARGET_FILE:${target}> -DINCLUDE=${ARG_INCLUDE} -DOUTPUT=${page}
            -P ${ACCELNAV_MAN_PAGE_SCRIPT}
        DEPENDS ${target} ${ARG_INCLUDE} ${ACCELNAV_MAN_PAGE_SCRIPT}
        COMMENT "Generating the manual page ${target}.1"
        VERBATIM)
    add_custom_target(${target}_man_page ALL DEPENDS "${page}" "${page}.gz")
    install(FILES "${page}.gz" DESTINATION "${CMAKE_INSTALL_MANDIR}/man1")
endfunction()
