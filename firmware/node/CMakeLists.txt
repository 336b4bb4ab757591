# FADEC actuator-controller node logic (C99, no OS): frames <-> controller. Depends on the
# law (vsv_law) and the codec (vsv_codec) only.
add_library(vsv_node STATIC vsv_node.c)
target_include_directories(vsv_node PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vsv_node PUBLIC vsv_law vsv_codec vsv_fw_headers)
set_target_properties(vsv_node PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
vsv_firmware_flags(vsv_node)

add_library(vsv_node_internal_headers INTERFACE)
target_include_directories(vsv_node_internal_headers INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
