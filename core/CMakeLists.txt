# accelnav_dsp: the estimator pipeline, plain C++ and Eigen (no Qt, enforced by its links).
# accelnav_core: dsp plus files, decoders, acquisition, the OpenIGTLink server and the command
# line (QtCore, QtSerialPort, QtNetwork, libOpenIGTLink; never QtWidgets).
add_subdirectory(dsp)

add_library(accelnav_core STATIC)
target_include_directories(accelnav_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(accelnav_core
    PUBLIC accelnav_dsp Qt6::Core Qt6::SerialPort Qt6::Network
    PRIVATE accelnav_openigtlink accelnav_warnings)
target_compile_definitions(accelnav_core PUBLIC ACCELNAV_VERSION="${PROJECT_VERSION}")
add_subdirectory(io)
add_subdirectory(acquisition)
add_subdirectory(cli)
add_subdirectory(igtl)
