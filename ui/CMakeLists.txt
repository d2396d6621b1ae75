# accelnav_ui: the console's widgets over accelnav_core (Qt Widgets and QCustomPlot;
# QCustomPlotQt6's target names Qt6::PrintSupport, found at the top level for it).

add_library(accelnav_ui STATIC
    app_icon.cpp
    app_settings.cpp
    calibration_check_page.cpp
    calibration_intro_page.cpp
    calibration_poses_page.cpp
    calibration_result_page.cpp
    calibration_status.cpp
    calibration_wizard.cpp
    chained_path_view.cpp
    controller_sample_feed.cpp
    experiment_report_window.cpp
    file_choosers.cpp
    live_plots.cpp
    main_window.cpp
    plot_refresher.cpp
    igtl_settings_dialog.cpp
    plot_style.cpp
    pose_capture.cpp
    pose_picture.cpp
    raw_sample_feed.cpp
    review_figures.cpp
    review_job.cpp
    session_review.cpp
    source_panel.cpp
    stroke_readout.cpp
    stroke_table_model.cpp
    source_messages.cpp
    stroke_warnings.cpp
    trajectory_view.cpp
    translations.cpp
)
target_include_directories(accelnav_ui PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(accelnav_ui
    PUBLIC accelnav_core Qt6::Widgets QCustomPlotQt6::QCustomPlotQt6
    PRIVATE accelnav_warnings)
target_compile_definitions(accelnav_ui PRIVATE QT_NO_CAST_FROM_ASCII)
# Where the installed .qm files are, seen from the binary (cmake/AccelnavInstallDirs.cmake).
set_source_files_properties(translations.cpp PROPERTIES
    COMPILE_DEFINITIONS ACCELNAV_TRANSLATIONS_FROM_BINDIR="${ACCELNAV_TRANSLATIONS_FROM_BINDIR}")
# QCustomPlot's header and QtWidgets dominate the compile time of every file here.
target_precompile_headers(accelnav_ui PRIVATE <qcustomplot.h> <QtWidgets>)

# Spanish translation: lupdate scans this target's sources; the .qm files are embedded
# under :/i18n and picked by locale (translations.cpp).
# The experiment report's PDF texts live in core/report and are scanned with these.
get_target_property(accelnav_ui_sources accelnav_ui SOURCES)
qt_add_translations(accelnav_ui
    TS_FILES ${ACCELNAV_TS_FILES}
    SOURCES ${accelnav_ui_sources} ${ACCELNAV_REPORT_TRANSLATED_SOURCES}
    RESOURCE_PREFIX /i18n
    LUPDATE_OPTIONS -no-obsolete -locations relative)
