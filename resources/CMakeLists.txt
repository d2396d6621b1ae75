# The console's resources: translations (built to .qm and embedded by ui/CMakeLists.txt,
# which owns the sources lupdate scans) and the desktop entry.
set(ACCELNAV_TS_FILES
    ${CMAKE_CURRENT_SOURCE_DIR}/translations/accelnav_es.ts
    PARENT_SCOPE)
set(ACCELNAV_RESOURCES_DIR ${CMAKE_CURRENT_SOURCE_DIR} PARENT_SCOPE)
