# Thin composition roots: each executable is a main.cpp over the libraries.
add_executable(accelnav-cli cli_main.cpp)
target_link_libraries(accelnav-cli PRIVATE accelnav_core accelnav_warnings)

# The console (issue 5): opens on the simulated pointer when nothing else is configured.
if(ACCELNAV_BUILD_GUI)
    add_executable(accelnav gui_main.cpp)
    target_link_libraries(accelnav PRIVATE accelnav_ui accelnav_warnings)
endif()
