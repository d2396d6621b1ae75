# Thin composition roots: each executable is a main.cpp over the libraries.
add_executable(accelnav-cli cli_main.cpp)
target_link_libraries(accelnav-cli PRIVATE accelnav_core accelnav_warnings)
