# The two node programs of a two-process SIL over SocketCAN (issue 6, docs/two-node.md):
#   vsv-ctrl-node   the controller firmware's Linux port (firmware/port/linux) + its options
#   vsv-plant-node  the plant, sensor interface and FADEC (hil/sil's bus link)
# Output next to vsv-sil (vsv-sil run --bus starts them from its own directory).
# Under VSV_SANITIZE they run in the UML guest, where ASan cannot: see tests/vcan.
foreach(node ctrl plant)
  add_executable(vsv-${node}-node ${node}_node_main.cpp)
  target_link_libraries(vsv-${node}-node PRIVATE vsv_sil)
  set_target_properties(vsv-${node}-node PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/hil)
  vsv_host_flags(vsv-${node}-node)
endforeach()
target_link_libraries(vsv-ctrl-node PRIVATE vsv_port_linux)
