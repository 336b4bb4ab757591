# Linux SocketCAN port of the controller firmware (vsv_port.h): C99 logic + a C11 file for the
# SocketCAN calls (<linux/can.h> has an anonymous union). Used by hil/nodes/vsv-ctrl-node.
add_library(vsv_port_linux STATIC vsv_port_linux.c vsv_linux_main.c vsv_port_socketcan.c)
target_include_directories(vsv_port_linux PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vsv_port_linux PUBLIC vsv_node vsv_codec vsv_fw_headers)
set_target_properties(vsv_port_linux PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
set_source_files_properties(vsv_port_socketcan.c PROPERTIES COMPILE_OPTIONS "-std=c11")
vsv_firmware_flags(vsv_port_linux)
