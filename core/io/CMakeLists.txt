# Sources of accelnav_core's io part.
target_sources(accelnav_core PRIVATE
    session_reader.cpp
    session_writer.cpp
    json_fields.cpp
    calibration_file.cpp
    result_file.cpp
    ground_truth_file.cpp
)
