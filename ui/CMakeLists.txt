# accelnav_ui: the console's widgets over accelnav_core (Qt Widgets and QCustomPlot;
# QCustomPlotQt6's target names Qt6::PrintSupport, found at the top level for it).

add_library(accelnav_ui STATIC
    # console-wide: settings, translations, the window icon
    app_icon.cpp
    app_settings.cpp
    translations.cpp
    # live/: the main window, its source panel, plots, readout, OpenIGTLink settings
    live/calibration_status.cpp
    live/controller_sample_feed.cpp
    live/igtl_settings_dialog.cpp
    live/live_plots.cpp
    live/main_window.cpp
    live/source_messages.cpp
    live/source_panel.cpp
    live/stroke_readout.cpp
    # calibration/: the calibration wizard: its pages, live pose recognition and the pivot step
    calibration/calibration_check_page.cpp
    calibration/calibration_intro_page.cpp
    calibration/calibration_pivot_page.cpp
    calibration/calibration_poses_page.cpp
    calibration/calibration_result_page.cpp
    calibration/calibration_wizard.cpp
    calibration/pivot_capture.cpp
    calibration/pivot_coverage.cpp
    calibration/pose_capture.cpp
    calibration/pose_picture.cpp
    calibration/raw_sample_feed.cpp
    # review/: the session review window, its 6-axis panel and its background job
    review/imu_review_panel.cpp
    review/review_figures.cpp
    review/review_job.cpp
    review/session_review.cpp
    # report/: the experiment report window
    report/experiment_report_window.cpp
    # widgets/: shared by the windows: plot helpers, trajectory and chained path views, stroke table, choosers
    widgets/chained_path_view.cpp
    widgets/file_choosers.cpp
    widgets/plot_export.cpp
    widgets/plot_refresher.cpp
    widgets/plot_style.cpp
    widgets/stroke_table_model.cpp
    widgets/stroke_warnings.cpp
    widgets/trajectory_view.cpp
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
