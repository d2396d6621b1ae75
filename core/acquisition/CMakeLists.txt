# Sources of accelnav_core's acquisition part. Headers with Q_OBJECT are listed so AUTOMOC
# runs on them.
target_sources(accelnav_core PRIVATE
    live_types.h
    live_types.cpp
    sample_source.h
    sample_source.cpp
    drop_counter.h
    drop_counter.cpp
    paced_source.h
    paced_source.cpp
    serial_source.h
    serial_source.cpp
    file_replay_source.h
    file_replay_source.cpp
    simulated_source.h
    simulated_source.cpp
    raw_byte_recorder.h
    raw_byte_recorder.cpp
    session_recorder.h
    session_recorder.cpp
    live_pipeline.h
    live_pipeline.cpp
    acquisition_worker.h
    acquisition_worker.cpp
    acquisition_controller.h
    acquisition_controller.cpp
    live_navigation.h
    live_navigation.cpp
)
