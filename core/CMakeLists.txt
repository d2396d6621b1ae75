# accelnav_dsp: the estimator pipeline, plain C++ and Eigen (no Qt, enforced by its links).
# accelnav_core: dsp plus files, decoders, acquisition, the OpenIGTLink server, the
# experiment report and the command line (QtCore, QtSerialPort, QtNetwork, libOpenIGTLink, CLI11;
# QtGui privately, for the report's PDF; never QtWidgets).
add_subdirectory(dsp)

add_library(accelnav_core STATIC)
target_include_directories(accelnav_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(accelnav_core
    PUBLIC accelnav_dsp Qt6::Core Qt6::SerialPort Qt6::Network
    PRIVATE Qt6::Gui CLI11::CLI11 accelnav_openigtlink accelnav_warnings)
target_compile_definitions(accelnav_core PUBLIC ACCELNAV_VERSION="${PROJECT_VERSION}")
add_subdirectory(io)
add_subdirectory(acquisition)
add_subdirectory(cli)
add_subdirectory(report)
set(ACCELNAV_REPORT_TRANSLATED_SOURCES ${ACCELNAV_REPORT_TRANSLATED_SOURCES} PARENT_SCOPE)
add_subdirectory(igtl)
