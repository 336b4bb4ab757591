# vsv_transport: the harness' CAN bus interface (vsv/transport/bus.hpp), the deterministic
# in-process bus, the SocketCAN bus and the candump-format logger. Host C++17, Linux only
# (<linux/can.h>); it builds on kernels without CAN, where SocketCanBus reports that at open.
add_library(vsv_transport
    src/bus.cpp
    src/in_process_bus.cpp
    src/candump_log.cpp
    src/socketcan_bus.cpp)
add_library(vsv::transport ALIAS vsv_transport)
target_include_directories(vsv_transport PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
find_package(Threads REQUIRED)
target_link_libraries(vsv_transport PUBLIC Threads::Threads)
vsv_host_flags(vsv_transport)
