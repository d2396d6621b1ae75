# The console's resources: translations (built to .qm and embedded by ui/CMakeLists.txt,
# which owns the sources lupdate scans), the desktop entry and its icon (drawn by
# ui/app_icon.cpp, which also gives the window its icon). The .ts file is the master of
# the Spanish texts: after changing strings in the code,
#   cmake --build <dir> --target accelnav_ui_lupdate
# adds the new messages as unfinished (with where each is used) and keeps every
# translation; translate them in Qt Linguist (linguist translations/accelnav_es.ts), or
# for a batch write a throw-away table and run
#   python3 translations/fill_unfinished.py TABLE.py translations/accelnav_es.ts
# which fills only unfinished messages and names the table entries that match none.
# tst_translations fails while any message is unfinished or its placeholders differ.
set(ACCELNAV_TS_FILES
    ${CMAKE_CURRENT_SOURCE_DIR}/translations/accelnav_es.ts)
set(ACCELNAV_TS_FILES ${ACCELNAV_TS_FILES} PARENT_SCOPE)
set(ACCELNAV_RESOURCES_DIR ${CMAKE_CURRENT_SOURCE_DIR} PARENT_SCOPE)

# --- installed with the console (cmake/AccelnavInstallDirs.cmake has the layout) ---
install(FILES accelnav.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)

# The icon at the hicolor theme's usual sizes, drawn at build time by the window icon's
# own code (icons/render_icons.cpp) so no size is a blurred copy of another.
set(ACCELNAV_ICON_SIZES 16 22 24 32 48 64 128 256)
set(icon_theme_dir ${CMAKE_CURRENT_BINARY_DIR}/hicolor)
set(icon_files "")
foreach(size IN LISTS ACCELNAV_ICON_SIZES)
    list(APPEND icon_files ${icon_theme_dir}/${size}x${size}/apps/accelnav.png)
endforeach()
add_executable(accelnav_render_icons icons/render_icons.cpp)
target_link_libraries(accelnav_render_icons PRIVATE accelnav_ui accelnav_warnings)
add_custom_command(OUTPUT ${icon_files}
    COMMAND accelnav_render_icons ${icon_theme_dir} ${ACCELNAV_ICON_SIZES}
    DEPENDS accelnav_render_icons
    COMMENT "Drawing the accelnav icon at ${ACCELNAV_ICON_SIZES} px"
    VERBATIM)
add_custom_target(accelnav_icons ALL DEPENDS ${icon_files})
install(DIRECTORY ${icon_theme_dir}/ DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor)

# The .qm files for share/accelnav/translations, where the installed console looks first
# (ui/translations.cpp); the copies embedded in the binary remain its fallback.
add_custom_target(accelnav_installed_translations ALL)
qt_add_lrelease(accelnav_installed_translations
    TS_FILES ${ACCELNAV_TS_FILES}
    NO_GLOBAL_TARGET
    QM_FILES_OUTPUT_VARIABLE accelnav_qm_files)
install(FILES ${accelnav_qm_files} DESTINATION ${ACCELNAV_INSTALL_TRANSLATIONSDIR})
