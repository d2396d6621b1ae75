# cmake -DHELP2MAN=… -DGZIP=… -DPROGRAM=<path> -DINCLUDE=<file.h2m> -DOUTPUT=<name.1> -P this
# Runs help2man on PROGRAM, joins the usage continuation lines help2man splits off, and
# writes OUTPUT and OUTPUT.gz. Called by accelnav_add_man_page (AccelnavManPage.cmake).
cmake_minimum_required(VERSION 3.25)

# The program is run by its bare name from PATH so that the page shows `accelnav-cli`,
# not the build directory (Qt's --help prints the name it was started as).
get_filename_component(program_dir "${PROGRAM}" DIRECTORY)
get_filename_component(program_name "${PROGRAM}" NAME)
set(ENV{PATH} "${program_dir}:$ENV{PATH}")
# In the sanitizer presets, --help may leave Qt's objects behind when it exits, which is
# no fault of the page; LeakSanitizer would fail help2man for it.
set(ENV{ASAN_OPTIONS} "detect_leaks=0")

# C.UTF-8 keeps the help's § and … (help2man's default C locale turns them into '?').
execute_process(
    COMMAND "${HELP2MAN}" --no-info --locale=C.UTF-8 --include=${INCLUDE} --output=${OUTPUT} ${program_name}
    RESULT_VARIABLE status)
if(NOT status EQUAL 0)
    message(FATAL_ERROR "help2man ${program_name}: ${status}")
endif()

# A usage line continued on the next lines is indented deeper than the usage itself, which
# help2man reads as a new paragraph: the continuation (a line starting with an option in
# brackets) is joined back to the usage it continues.
file(READ "${OUTPUT}" page)
string(REGEX REPLACE "\n\\.IP\n(\\[\\\\-)" "\n\\1" page "${page}")
# A list of choices (running-sum|trapezoid|…) may be wider than the terminal: troff may
# break it after each '|' (\: is a break point that prints nothing).
string(REPLACE "|" "|\\:" page "${page}")
file(WRITE "${OUTPUT}" "${page}")

execute_process(COMMAND "${GZIP}" -9 -n -k -f "${OUTPUT}" RESULT_VARIABLE status)
if(NOT status EQUAL 0)
    message(FATAL_ERROR "gzip ${OUTPUT}: ${status}")
endif()
