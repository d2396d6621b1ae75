# Sources of accelnav_core's igtl part: the OpenIGTLink server (QtNetwork, libOpenIGTLink).
target_sources(accelnav_core PRIVATE
    igtl_messages.h
    igtl_messages.cpp
    transform_pacer.h
    transform_pacer.cpp
    igtl_server.h
    igtl_server.cpp
)
