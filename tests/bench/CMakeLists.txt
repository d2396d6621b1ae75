# Benchmarks: executables that print figures (never timed tests).
add_executable(bench_accuracy bench_accuracy.cpp)
target_link_libraries(bench_accuracy PRIVATE accelnav_dsp accelnav_warnings)
target_compile_definitions(bench_accuracy PRIVATE ACCELNAV_DATA_DIR="${ACCELNAV_DATA_DIR}")
# Live acquisition latency and CPU on the pseudo-terminal ZSTAR3 stand-in of the tests.
add_executable(bench_latency bench_latency.cpp)
target_link_libraries(bench_latency PRIVATE accelnav_core accelnav_fake_zstar3_stick accelnav_openigtlink accelnav_warnings)
target_include_directories(bench_latency PRIVATE ${PROJECT_SOURCE_DIR}/tests)   # the OpenIGTLink test client
# The same variants on a folder of sessions with ground truth (e.g. independent_sim's sets).
add_executable(bench_sessions bench_sessions.cpp)
target_link_libraries(bench_sessions PRIVATE accelnav_core accelnav_warnings)
