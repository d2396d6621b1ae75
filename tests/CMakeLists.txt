# One Qt Test executable per unit (cmake/AccelnavTest.cmake). Labels group them:
# dsp, io, calibration, acquisition (also run under ThreadSanitizer), cli, ui.

# --- dsp: the estimator pipeline ---
accelnav_add_test(NAME tst_stroke_pipeline SOURCES tst_stroke_pipeline.cpp LIBS accelnav_dsp LABELS dsp)
accelnav_add_test(NAME tst_integrator SOURCES tst_integrator.cpp LIBS accelnav_dsp LABELS dsp)
accelnav_add_test(NAME tst_fir_filter SOURCES tst_fir_filter.cpp LIBS accelnav_dsp LABELS dsp)
accelnav_add_test(NAME tst_finding SOURCES tst_finding.cpp LIBS accelnav_dsp LABELS dsp)
accelnav_add_test(NAME tst_tilt SOURCES tst_tilt.cpp LIBS accelnav_dsp LABELS dsp)
accelnav_add_test(NAME tst_rotation SOURCES tst_rotation.cpp LIBS accelnav_dsp LABELS dsp)
accelnav_add_test(NAME tst_gravity_removal SOURCES tst_gravity_removal.cpp LIBS accelnav_dsp LABELS dsp)
accelnav_add_test(NAME tst_calibration_apply SOURCES tst_calibration_apply.cpp LIBS accelnav_dsp LABELS dsp)
accelnav_add_test(NAME tst_zvc SOURCES tst_zvc.cpp LIBS accelnav_dsp LABELS dsp)
accelnav_add_test(NAME tst_statistics SOURCES tst_statistics.cpp LIBS accelnav_dsp LABELS dsp)
accelnav_add_test(NAME tst_error_model SOURCES tst_error_model.cpp LIBS accelnav_dsp LABELS dsp)
accelnav_add_test(NAME tst_segmentation SOURCES tst_segmentation.cpp LIBS accelnav_dsp LABELS dsp)
accelnav_add_test(NAME tst_stroke_estimator SOURCES tst_stroke_estimator.cpp LIBS accelnav_dsp LABELS dsp)
accelnav_add_test(NAME tst_position_tracker SOURCES tst_position_tracker.cpp LIBS accelnav_dsp LABELS dsp)
accelnav_add_test(NAME tst_pivot_calibration SOURCES tst_pivot_calibration.cpp pivot_test_recording.h LIBS accelnav_dsp LABELS dsp calibration)
accelnav_add_test(NAME tst_gyro_alignment SOURCES tst_gyro_alignment.cpp LIBS accelnav_dsp LABELS dsp calibration)

# --- simulator ---
accelnav_add_test(NAME tst_simulator SOURCES tst_simulator.cpp LIBS accelnav_dsp LABELS dsp)

# --- io: session, calibration and result files ---
accelnav_add_test(NAME tst_session_reader SOURCES tst_session_reader.cpp LIBS accelnav_core LABELS io)
accelnav_add_test(NAME tst_session_writer SOURCES tst_session_writer.cpp LIBS accelnav_core LABELS io)
accelnav_add_test(NAME tst_xio_reader SOURCES tst_xio_reader.cpp LIBS accelnav_core LABELS io)
accelnav_add_test(NAME tst_sample_clock SOURCES tst_sample_clock.cpp LIBS accelnav_dsp LABELS dsp)
accelnav_add_test(NAME tst_zero_velocity_detector SOURCES tst_zero_velocity_detector.cpp LIBS accelnav_dsp LABELS dsp)
accelnav_add_test(NAME tst_imu_pipeline SOURCES tst_imu_pipeline.cpp LIBS accelnav_core LABELS dsp)
accelnav_add_test(NAME tst_calibration_file SOURCES tst_calibration_file.cpp LIBS accelnav_core LABELS io)
accelnav_add_test(NAME tst_result_file SOURCES tst_result_file.cpp LIBS accelnav_core LABELS io)
accelnav_add_test(NAME tst_ground_truth_file SOURCES tst_ground_truth_file.cpp LIBS accelnav_core LABELS io)
# The fuzz targets' checks on the inputs that once broke them (tests/fuzz/regressions) and on the seed corpus.
accelnav_add_test(NAME tst_fuzz_regressions SOURCES tst_fuzz_regressions.cpp LIBS accelnav_fuzz_checks LABELS io)
target_compile_definitions(tst_fuzz_regressions PRIVATE ACCELNAV_FUZZ_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fuzz")

# --- the experiment report (its PDF needs QtGui's fonts, hence QTEST_MAIN and Qt6::Gui) ---
accelnav_add_test(NAME tst_experiment_report SOURCES tst_experiment_report.cpp LIBS accelnav_core Qt6::Gui LABELS report)

# --- calibration fitting ---
accelnav_add_test(NAME tst_still_pose_detector SOURCES tst_still_pose_detector.cpp LIBS accelnav_dsp LABELS calibration)
accelnav_add_test(NAME tst_calibration_fit SOURCES tst_calibration_fit.cpp LIBS accelnav_dsp LABELS calibration)

# --- decoders and acquisition ---
accelnav_add_test(NAME tst_zstar3_decoder SOURCES tst_zstar3_decoder.cpp LIBS accelnav_core LABELS acquisition)
accelnav_add_test(NAME tst_zstar3_protocol SOURCES tst_zstar3_protocol.cpp LIBS accelnav_core LABELS acquisition)
accelnav_add_test(NAME tst_line_decoder SOURCES tst_line_decoder.cpp LIBS accelnav_core LABELS acquisition)
# A ZSTAR3 stick stand-in on a pseudo-terminal, shared by the acquisition tests and bench_latency;
# tsan_defaults.cpp: the ThreadSanitizer options an uninstrumented Qt needs (see the file).
add_library(accelnav_fake_zstar3_stick STATIC fake_zstar3_stick.cpp fake_zstar3_stick.h)
target_include_directories(accelnav_fake_zstar3_stick PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(accelnav_fake_zstar3_stick PUBLIC accelnav_core PRIVATE accelnav_warnings)
accelnav_add_test(NAME tst_serial_source SOURCES tst_serial_source.cpp tsan_defaults.cpp
    LIBS accelnav_core accelnav_fake_zstar3_stick LABELS acquisition TIMEOUT 120)
accelnav_add_test(NAME tst_acquisition_worker SOURCES tst_acquisition_worker.cpp tsan_defaults.cpp
    LIBS accelnav_core accelnav_fake_zstar3_stick LABELS acquisition TIMEOUT 120)
accelnav_add_test(NAME tst_recorder SOURCES tst_recorder.cpp tsan_defaults.cpp
    LIBS accelnav_core accelnav_fake_zstar3_stick LABELS acquisition TIMEOUT 120)
# The SIGKILL and SIGINT cases run the real accelnav-cli record in a child process.
target_compile_definitions(tst_recorder PRIVATE ACCELNAV_CLI_PATH="$<TARGET_FILE:accelnav-cli>")
add_dependencies(tst_recorder accelnav-cli)
accelnav_add_test(NAME tst_file_replay_source SOURCES tst_file_replay_source.cpp tsan_defaults.cpp
    LIBS accelnav_core LABELS acquisition TIMEOUT 120)
accelnav_add_test(NAME tst_simulated_source SOURCES tst_simulated_source.cpp tsan_defaults.cpp
    LIBS accelnav_core LABELS acquisition TIMEOUT 120)
accelnav_add_test(NAME tst_cli_live SOURCES tst_cli_live.cpp tsan_defaults.cpp igtl_test_client.h
    LIBS accelnav_core accelnav_fake_zstar3_stick accelnav_openigtlink LABELS acquisition cli igtl TIMEOUT 180)

# --- OpenIGTLink server ---
# Its clients unpack with libOpenIGTLink, an implementation independent of accelnav's.
accelnav_add_test(NAME tst_igtl_server SOURCES tst_igtl_server.cpp igtl_test_client.h
    LIBS accelnav_core accelnav_openigtlink LABELS igtl TIMEOUT 180)
# Debian's own example client (openigtlink-examples), built as it ships, for the live tests.
set(ACCELNAV_IGTL_RECEIVE_CLIENT_SOURCE /usr/share/doc/openigtlink-examples/examples/Receiver/ReceiveClient.cxx)
if(NOT EXISTS ${ACCELNAV_IGTL_RECEIVE_CLIENT_SOURCE})
    message(FATAL_ERROR "${ACCELNAV_IGTL_RECEIVE_CLIENT_SOURCE} is missing: install openigtlink-examples (.ci/install-deps)")
endif()
add_executable(igtl_receive_client ${ACCELNAV_IGTL_RECEIVE_CLIENT_SOURCE})
target_compile_options(igtl_receive_client PRIVATE -w)   # the example's own code, not held to accelnav's warnings
target_link_libraries(igtl_receive_client PRIVATE accelnav_openigtlink)
target_compile_definitions(tst_cli_live PRIVATE ACCELNAV_IGTL_RECEIVE_CLIENT="$<TARGET_FILE:igtl_receive_client>")
add_dependencies(tst_cli_live igtl_receive_client)

# --- command line ---
# The grammar in-process, against the parses recorded in fixtures/cli_options.
accelnav_add_test(NAME tst_cli_options SOURCES tst_cli_options.cpp LIBS accelnav_core LABELS cli)
accelnav_add_test(NAME tst_cli SOURCES tst_cli.cpp pivot_test_recording.h LIBS accelnav_core LABELS cli)
target_compile_definitions(tst_cli PRIVATE ACCELNAV_CLI="$<TARGET_FILE:accelnav-cli>")
add_dependencies(tst_cli accelnav-cli)
accelnav_add_test(NAME tst_report_command SOURCES tst_report_command.cpp LIBS accelnav_core LABELS cli report)
target_compile_definitions(tst_report_command PRIVATE ACCELNAV_CLI="$<TARGET_FILE:accelnav-cli>")
add_dependencies(tst_report_command accelnav-cli)
# Mutated sessions, calibrations and recordings through the real accelnav-cli; mutated serial streams through the decoders.
accelnav_add_test(NAME tst_malformed_inputs SOURCES tst_malformed_inputs.cpp LIBS accelnav_core LABELS cli TIMEOUT 600)
target_compile_definitions(tst_malformed_inputs PRIVATE ACCELNAV_CLI="$<TARGET_FILE:accelnav-cli>")
add_dependencies(tst_malformed_inputs accelnav-cli)

# --- documentation: every citation of docs/ resolves (the checker first finds planted mistakes) ---
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME check_doc_references COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_doc_references.py ${PROJECT_SOURCE_DIR})

# --- ui ---
if(ACCELNAV_BUILD_GUI)
    accelnav_add_test(NAME tst_pose_capture SOURCES tst_pose_capture.cpp console_test_support.h LIBS accelnav_ui LABELS ui)
    accelnav_add_test(NAME tst_trajectory_view SOURCES tst_trajectory_view.cpp console_test_support.h
        LIBS accelnav_ui GUI LABELS ui)
    accelnav_add_test(NAME tst_calibration_wizard SOURCES tst_calibration_wizard.cpp console_test_support.h pivot_test_recording.h
        LIBS accelnav_ui GUI LABELS ui TIMEOUT 120)
    target_compile_definitions(tst_calibration_wizard PRIVATE ACCELNAV_CLI="$<TARGET_FILE:accelnav-cli>")
    add_dependencies(tst_calibration_wizard accelnav-cli)
    accelnav_add_test(NAME tst_session_review SOURCES tst_session_review.cpp console_test_support.h
        LIBS accelnav_ui GUI LABELS ui TIMEOUT 120)
    target_compile_definitions(tst_session_review PRIVATE ACCELNAV_CLI="$<TARGET_FILE:accelnav-cli>")
    add_dependencies(tst_session_review accelnav-cli)
    accelnav_add_test(NAME tst_main_window SOURCES tst_main_window.cpp console_test_support.h igtl_test_client.h
        LIBS accelnav_ui accelnav_fake_zstar3_stick accelnav_openigtlink GUI LABELS ui TIMEOUT 180)
    accelnav_add_test(NAME tst_screenshots SOURCES tst_screenshots.cpp console_test_support.h
        LIBS accelnav_ui GUI LABELS ui TIMEOUT 120)
    accelnav_add_test(NAME tst_first_run SOURCES tst_first_run.cpp console_test_support.h
        LIBS accelnav_ui GUI LABELS ui TIMEOUT 180)
    accelnav_add_test(NAME tst_experiment_report_window SOURCES tst_experiment_report_window.cpp console_test_support.h
        LIBS accelnav_ui GUI LABELS ui report TIMEOUT 120)
    target_compile_definitions(tst_experiment_report_window PRIVATE ACCELNAV_SCREENSHOT_DIR="${CMAKE_CURRENT_BINARY_DIR}/screenshots")
    accelnav_add_test(NAME tst_translations SOURCES tst_translations.cpp console_test_support.h
        LIBS accelnav_ui GUI LABELS ui)
    target_compile_definitions(tst_translations PRIVATE ACCELNAV_TS_FILE="${PROJECT_SOURCE_DIR}/resources/translations/accelnav_es.ts")
    # The real console binary with an empty environment: --help, --version and its manual page.
    accelnav_add_test(NAME tst_console_command_line SOURCES tst_console_command_line.cpp LIBS Qt6::Core LABELS ui)
    target_compile_definitions(tst_console_command_line PRIVATE
        ACCELNAV_CONSOLE="$<TARGET_FILE:accelnav>" ACCELNAV_VERSION="${PROJECT_VERSION}"
        ACCELNAV_CMAKE="${CMAKE_COMMAND}" ACCELNAV_HELP2MAN="${ACCELNAV_HELP2MAN}" ACCELNAV_GZIP="${ACCELNAV_GZIP}"
        ACCELNAV_MAN_PAGE_SCRIPT="${PROJECT_SOURCE_DIR}/cmake/accelnav_make_man_page.cmake"
        ACCELNAV_MAN_INCLUDE="${PROJECT_SOURCE_DIR}/resources/man/accelnav.h2m")
    add_dependencies(tst_console_command_line accelnav)
    # The screenshots land in the build tree, never in the sources.
    target_compile_definitions(tst_screenshots PRIVATE ACCELNAV_SCREENSHOT_DIR="${CMAKE_CURRENT_BINARY_DIR}/screenshots")
    if(ACCELNAV_BUILD_BENCHMARKS)
        # GUI event-loop latency at 120 Hz x 16 boards (a benchmark, not a test).
        # --six-axis-line: a 6-axis line-protocol pointer at 400 Hz instead.
        add_executable(bench_console_latency bench/bench_console_latency.cpp bench/line_pointer_pty.cpp bench/line_pointer_pty.h)
        target_link_libraries(bench_console_latency PRIVATE accelnav_ui accelnav_fake_zstar3_stick accelnav_warnings)
    endif()
endif()

if(ACCELNAV_BUILD_BENCHMARKS)
    add_subdirectory(bench)
endif()
# tests/fuzz (the fuzz checks and the libFuzzer targets) is entered from the top level.
add_subdirectory(install)   # `cmake --install` of this build into a temporary prefix
