# The console's resources: translations (built to .qm and embedded by ui/CMakeLists.txt,
# which owns the sources lupdate scans), the desktop entry and its icon (drawn by
# ui/app_icon.cpp, which also gives the window its icon). Updating the Spanish texts:
#   cmake --build <dir> --target accelnav_ui_lupdate
#   python3 translations/apply_translations.py translations/accelnav_es_texts.py translations/accelnav_es.ts
set(ACCELNAV_TS_FILES
    ${CMAKE_CURRENT_SOURCE_DIR}/translations/accelnav_es.ts
    PARENT_SCOPE)
set(ACCELNAV_RESOURCES_DIR ${CMAKE_CURRENT_SOURCE_DIR} PARENT_SCOPE)
