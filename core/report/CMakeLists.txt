# Sources of accelnav_core's report part: the experiment report of the seed's chapter 4
# over recorded sessions, its files and its PDF (QtGui's PDF writer; no widgets).
target_sources(accelnav_core PRIVATE
    experiment_report.cpp
    thesis_appendix.cpp
    session_inputs.cpp
    experiment_runner.cpp
    imu_session_run.cpp
    report_files.cpp
    report_pdf.cpp
)
# The seed's Appendix A goes inside the library, so a report always has its thesis row.
qt_add_resources(accelnav_core accelnav_thesis_appendix
    PREFIX /accelnav
    BASE ${ACCELNAV_DATA_DIR}
    FILES ${ACCELNAV_DATA_DIR}/thesis/appendix_a.csv)
# The report's texts are translated with the console's (resources/translations).
set(ACCELNAV_REPORT_TRANSLATED_SOURCES
    ${CMAKE_CURRENT_SOURCE_DIR}/thesis_appendix.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/report_pdf.cpp
    PARENT_SCOPE)
