# accelnav_add_test(NAME <tst_unit> SOURCES <files> LIBS <targets> [GUI] [LABELS <l>...] [TIMEOUT <s>])
# One Qt Test executable per unit, registered with CTest. GUI tests run on the
# offscreen platform so they need no display.
function(accelnav_add_test)
    cmake_parse_arguments(ARG "GUI" "NAME;TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
    add_executable(${ARG_NAME} ${ARG_SOURCES})
    target_link_libraries(${ARG_NAME} PRIVATE ${ARG_LIBS} Qt6::Test accelnav_warnings)
    target_compile_definitions(${ARG_NAME} PRIVATE
        ACCELNAV_DATA_DIR="${ACCELNAV_DATA_DIR}"
        ACCELNAV_TEST_FIXTURES="${CMAKE_CURRENT_SOURCE_DIR}/fixtures")
    add_test(NAME ${ARG_NAME} COMMAND ${ARG_NAME})
    set(env "QT_QPA_PLATFORM=offscreen")
    if(NOT ARG_TIMEOUT)
        set(ARG_TIMEOUT 300)
    endif()
    set_tests_properties(${ARG_NAME} PROPERTIES
        ENVIRONMENT "${env}" TIMEOUT ${ARG_TIMEOUT} LABELS "${ARG_LABELS}")
endfunction()
