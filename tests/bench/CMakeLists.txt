# Benchmarks: executables that print figures (never timed tests).
add_executable(bench_accuracy bench_accuracy.cpp)
target_link_libraries(bench_accuracy PRIVATE accelnav_dsp accelnav_warnings)
target_compile_definitions(bench_accuracy PRIVATE ACCELNAV_DATA_DIR="${ACCELNAV_DATA_DIR}")
