# Sources of accelnav_core's io part.
target_sources(accelnav_core PRIVATE
    zstar3_protocol.cpp
    zstar3_commands.cpp
    zstar3_session.cpp
    zstar3_decoder.cpp
    line_decoder.cpp
    session_reader.cpp
    session_reader_lines.cpp
    text_fields.cpp
    session_writer.cpp
    json_fields.cpp
    file_io.cpp
    calibration_file.cpp
    result_file.cpp
    ground_truth_file.cpp
)
