# The checks every outside input must pass (accelnav_fuzz_checks), shared by the libFuzzer
# executables below (ACCELNAV_BUILD_FUZZERS, the `fuzz` preset) and by tst_fuzz_regressions
# (the normal test suite), so a fuzzer finding and its regression test run the same code.
# Entered from the top-level CMakeLists.txt, which adds this directory when tests or
# fuzzers are on (the `fuzz` preset builds no tests).
add_library(accelnav_fuzz_checks STATIC
    fuzz_checks.h
    fuzz_support.h
    fuzz_targets.cpp
    check_zstar3_decoder.cpp
    check_line_decoder.cpp
    check_session_reader.cpp
    check_json_files.cpp
    check_cli_options.cpp)
target_include_directories(accelnav_fuzz_checks PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(accelnav_fuzz_checks PUBLIC accelnav_core PRIVATE accelnav_warnings)

if(NOT ACCELNAV_BUILD_FUZZERS)
    return()
endif()

if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "ACCELNAV_BUILD_FUZZERS needs clang (libFuzzer); use the `fuzz` preset")
endif()
if(NOT ACCELNAV_SANITIZERS MATCHES "address")
    # The coverage hooks of -fsanitize=fuzzer-no-link are resolved by the sanitizer runtime
    # in executables that are not fuzzers (accelnav-cli, the tests).
    message(FATAL_ERROR "ACCELNAV_BUILD_FUZZERS needs ACCELNAV_SANITIZERS to include address; use the `fuzz` preset")
endif()

# libFuzzer steers by the coverage of the code under test, so the libraries get the
# coverage instrumentation (without libFuzzer's main); only the fuzz executables link it.
foreach(library accelnav_dsp accelnav_core accelnav_fuzz_checks)
    target_compile_options(${library} PRIVATE -fsanitize=fuzzer-no-link)
endforeach()

set(ACCELNAV_FUZZ_TARGETS zstar3_decoder line_decoder session_reader calibration_file ground_truth_file cli_options)
foreach(name IN LISTS ACCELNAV_FUZZ_TARGETS)
    add_executable(fuzz_${name} fuzz_entry.cpp)
    target_compile_definitions(fuzz_${name} PRIVATE ACCELNAV_FUZZ_TARGET="${name}")
    target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(fuzz_${name} PRIVATE accelnav_fuzz_checks accelnav_warnings)
endforeach()

# Writes the generated part of the seed corpus (ZSTAR3 frames, line-protocol streams);
# tests/fuzz/README.md says when to run it.
add_executable(accelnav_fuzz_seeds make_fuzz_seeds.cpp)
target_link_libraries(accelnav_fuzz_seeds PRIVATE accelnav_core accelnav_warnings)
