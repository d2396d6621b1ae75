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
    ${CMAKE_CURRENT_SOURCE_DIR}/translations/accelnav_es.ts
    PARENT_SCOPE)
set(ACCELNAV_RESOURCES_DIR ${CMAKE_CURRENT_SOURCE_DIR} PARENT_SCOPE)
