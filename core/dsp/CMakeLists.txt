add_library(accelnav_dsp STATIC
    finding.cpp
    calibration.cpp
    still_pose_detector.cpp
    quantised_mean.cpp
    calibration_fit.cpp
    calibration_solver.cpp
    calibration_verdict.cpp
    fir_filter.cpp
    integrator.cpp
    tilt.cpp
    rotation.cpp
    gravity_trend.cpp
    rest_levels.cpp
    zvc.cpp
    segmentation.cpp
    error_model.cpp
    simulator.cpp
    simulator_scenarios.cpp
    simulator_imu.cpp
    pipeline_settings.cpp
    pipeline_choice.cpp
    statistics.cpp
    stroke_estimator.cpp
    stroke_pipeline.cpp
    accuracy.cpp
    position_tracker.cpp
    inertial/sample_clock.cpp
    inertial/strapdown.cpp
    inertial/error_state_filter.cpp
    inertial/zero_velocity_detector.cpp
    inertial/tip_stillness_detector.cpp
    inertial/imu_pipeline.cpp
    inertial/pivot_calibration.cpp
    inertial/gyro_alignment.cpp
)
target_include_directories(accelnav_dsp PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(accelnav_dsp PUBLIC Eigen3::Eigen PRIVATE accelnav_warnings)
