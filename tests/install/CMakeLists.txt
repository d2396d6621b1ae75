# tst_install: `cmake --install` of this build directory into a temporary prefix, then the
# installed files and the installed accelnav-cli (no cpack here: it is slow, and the files
# it packs are exactly these).
accelnav_add_test(NAME tst_install SOURCES tst_install.cpp LIBS Qt6::Gui LABELS install)
if(ACCELNAV_BUILD_GUI)
    set(gui 1)
else()
    set(gui 0)
endif()
target_compile_definitions(tst_install PRIVATE
    CMAKE_COMMAND="${CMAKE_COMMAND}"
    ACCELNAV_BUILD_DIR="${PROJECT_BINARY_DIR}"
    ACCELNAV_BUILD_GUI=${gui}
    ACCELNAV_VERSION="${PROJECT_VERSION}"
    ACCELNAV_CLI="$<TARGET_FILE:accelnav-cli>"
    ACCELNAV_TRANSLATIONS_FROM_BINDIR="${ACCELNAV_TRANSLATIONS_FROM_BINDIR}")
# Building the test builds everything it installs.
add_dependencies(tst_install accelnav-cli accelnav-cli_man_page)
if(ACCELNAV_BUILD_GUI)
    add_dependencies(tst_install accelnav accelnav_man_page accelnav_icons accelnav_installed_translations)
endif()
