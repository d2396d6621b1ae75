# Thin composition roots: each executable is a main.cpp over the libraries.
add_executable(accelnav-cli cli_main.cpp)
target_link_libraries(accelnav-cli PRIVATE accelnav_core accelnav_warnings)

# The console (issue 5): opens on the simulated pointer when nothing else is configured.
if(ACCELNAV_BUILD_GUI)
    add_executable(accelnav gui_main.cpp)
    target_link_libraries(accelnav PRIVATE accelnav_ui accelnav_warnings)
endif()

# Installed (cmake/AccelnavInstallDirs.cmake has the layout): the programs, their manual
# pages made from their --help, and the demo session the manual's examples process.
include(AccelnavManPage)
install(TARGETS accelnav-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
accelnav_add_man_page(accelnav-cli INCLUDE ${PROJECT_SOURCE_DIR}/resources/man/accelnav-cli.h2m)
if(ACCELNAV_BUILD_GUI)
    install(TARGETS accelnav RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
    # --help and --version need no display (gui_main.cpp answers them before the QApplication).
    accelnav_add_man_page(accelnav INCLUDE ${PROJECT_SOURCE_DIR}/resources/man/accelnav.h2m)
endif()
install(DIRECTORY ${ACCELNAV_DATA_DIR}/demo/ DESTINATION ${ACCELNAV_INSTALL_DEMODIR})
