cmake_minimum_required(VERSION 3.25)

project(accelnav
    VERSION 0.1.0
    DESCRIPTION "Navigation console for an accelerometer-only surgical pointer"
    LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

option(ACCELNAV_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(ACCELNAV_BUILD_GUI "Build the Qt Widgets console (accelnav_ui, accelnav)" ON)
option(ACCELNAV_BUILD_TESTS "Build the Qt Test suite" ON)
option(ACCELNAV_BUILD_BENCHMARKS "Build the accuracy, speed and latency benchmarks" ON)
option(ACCELNAV_BUILD_FUZZERS "Build libFuzzer targets (needs clang)" OFF)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(AccelnavWarnings)
include(AccelnavSanitizers)
include(AccelnavInstallDirs)

find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui SerialPort Network)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CLI11 2.1 REQUIRED CONFIG)        # libcli11-dev: accelnav-cli's argument parser (header-only)
# Debian's libopenigtlink-dev 1.11: its config file sets variables only (no imported target),
# and its USE_FILE is left out on purpose, since it adds its compile flags to every target.
find_package(OpenIGTLink REQUIRED NO_MODULE)   # no version file is installed: checked below
if(OpenIGTLink_VERSION_MAJOR LESS 1 OR (OpenIGTLink_VERSION_MAJOR EQUAL 1 AND OpenIGTLink_VERSION_MINOR LESS 11))
    message(FATAL_ERROR "OpenIGTLink 1.11 or newer is needed, found ${OpenIGTLink_VERSION_MAJOR}.${OpenIGTLink_VERSION_MINOR}")
endif()
find_library(ACCELNAV_OPENIGTLINK_LIBRARY NAMES OpenIGTLink HINTS ${OpenIGTLink_LIBRARY_DIRS} REQUIRED)
add_library(accelnav_openigtlink INTERFACE)
target_include_directories(accelnav_openigtlink SYSTEM INTERFACE ${OpenIGTLink_INCLUDE_DIRS})
target_link_libraries(accelnav_openigtlink INTERFACE ${ACCELNAV_OPENIGTLINK_LIBRARY})
if(ACCELNAV_BUILD_GUI)
    find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets PrintSupport LinguistTools)
    find_package(QCustomPlotQt6 REQUIRED)
endif()
if(ACCELNAV_BUILD_TESTS)
    find_package(Qt6 6.4 REQUIRED COMPONENTS Test)
endif()

qt_standard_project_setup()

# The session files, calibrations and fixtures the demo and the tests read.
set(ACCELNAV_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")

add_subdirectory(core)
if(ACCELNAV_BUILD_GUI)
    add_subdirectory(resources)
    add_subdirectory(ui)
endif()
add_subdirectory(app)

if(ACCELNAV_BUILD_TESTS)
    enable_testing()
    include(AccelnavTest)
    add_subdirectory(tests)
endif()
# The fuzz checks, and with ACCELNAV_BUILD_FUZZERS the libFuzzer targets; entered here
# rather than from tests/ because the `fuzz` preset builds no tests.
if(ACCELNAV_BUILD_TESTS OR ACCELNAV_BUILD_FUZZERS)
    add_subdirectory(tests/fuzz)
endif()

# `cpack -G DEB` in a build directory makes accelnav_<version>_amd64.deb of what the
# install rules above put in place.
include(AccelnavPackage)
