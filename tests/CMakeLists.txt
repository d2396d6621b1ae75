# One Qt Test executable per unit (cmake/AccelnavTest.cmake). Labels group them:
# dsp, io, calibration, acquisition (also run under ThreadSanitizer), cli, ui.

# --- dsp: the estimator pipeline ---
accelnav_add_test(NAME tst_stroke_pipeline SOURCES tst_stroke_pipeline.cpp LIBS accelnav_dsp LABELS dsp)
accelnav_add_test(NAME tst_integrator SOURCES tst_integrator.cpp LIBS accelnav_dsp LABELS dsp)
accelnav_add_test(NAME tst_fir_filter SOURCES tst_fir_filter.cpp LIBS accelnav_dsp LABELS dsp)
accelnav_add_test(NAME tst_tilt SOURCES tst_tilt.cpp LIBS accelnav_dsp LABELS dsp)
accelnav_add_test(NAME tst_rotation SOURCES tst_rotation.cpp LIBS accelnav_dsp LABELS dsp)
accelnav_add_test(NAME tst_gravity_removal SOURCES tst_gravity_removal.cpp LIBS accelnav_dsp LABELS dsp)
accelnav_add_test(NAME tst_calibration_apply SOURCES tst_calibration_apply.cpp LIBS accelnav_dsp LABELS dsp)
accelnav_add_test(NAME tst_zvc SOURCES tst_zvc.cpp LIBS accelnav_dsp LABELS dsp)
accelnav_add_test(NAME tst_error_model SOURCES tst_error_model.cpp LIBS accelnav_dsp LABELS dsp)
accelnav_add_test(NAME tst_segmentation SOURCES tst_segmentation.cpp LIBS accelnav_dsp LABELS dsp)
accelnav_add_test(NAME tst_stroke_estimator SOURCES tst_stroke_estimator.cpp LIBS accelnav_dsp LABELS dsp)

# --- simulator ---
accelnav_add_test(NAME tst_simulator SOURCES tst_simulator.cpp LIBS accelnav_dsp LABELS dsp)

# --- io: session, calibration and result files ---
accelnav_add_test(NAME tst_session_reader SOURCES tst_session_reader.cpp LIBS accelnav_core LABELS io)
accelnav_add_test(NAME tst_session_writer SOURCES tst_session_writer.cpp LIBS accelnav_core LABELS io)
accelnav_add_test(NAME tst_calibration_file SOURCES tst_calibration_file.cpp LIBS accelnav_core LABELS io)
accelnav_add_test(NAME tst_result_file SOURCES tst_result_file.cpp LIBS accelnav_core LABELS io)
accelnav_add_test(NAME tst_ground_truth_file SOURCES tst_ground_truth_file.cpp LIBS accelnav_core LABELS io)

# --- calibration fitting ---
accelnav_add_test(NAME tst_still_pose_detector SOURCES tst_still_pose_detector.cpp LIBS accelnav_dsp LABELS calibration)
accelnav_add_test(NAME tst_calibration_fit SOURCES tst_calibration_fit.cpp LIBS accelnav_dsp LABELS calibration)

# --- decoders and acquisition ---
accelnav_add_test(NAME tst_zstar3_decoder SOURCES tst_zstar3_decoder.cpp LIBS accelnav_core LABELS acquisition)
accelnav_add_test(NAME tst_zstar3_protocol SOURCES tst_zstar3_protocol.cpp LIBS accelnav_core LABELS acquisition)
accelnav_add_test(NAME tst_line_decoder SOURCES tst_line_decoder.cpp LIBS accelnav_core LABELS acquisition)

# --- command line ---
accelnav_add_test(NAME tst_cli SOURCES tst_cli.cpp LIBS accelnav_core LABELS cli)
target_compile_definitions(tst_cli PRIVATE ACCELNAV_CLI="$<TARGET_FILE:accelnav-cli>")
add_dependencies(tst_cli accelnav-cli)

# --- ui ---

if(ACCELNAV_BUILD_BENCHMARKS)
    add_subdirectory(bench)
endif()
if(ACCELNAV_BUILD_FUZZERS)
    add_subdirectory(fuzz)
endif()
