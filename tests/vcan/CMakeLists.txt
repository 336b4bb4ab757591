# Transport tests (hil/transport).
#  * vsv_transport_test (label sil): the Bus contract against InProcessBus, the in-process
#    medium's own promises and the candump logger. Runs on the host; needs no kernel CAN.
#  * python-can/cantools read-back of a logger file (label sil).
#  * vcan.* (label vcan): the same Bus contract against SocketCanBus, SocketCAN-only cases and
#    a candump -l capture, run INSIDE a User-Mode Linux guest with a real vcan0 by
#    tools/uml/run-in-uml.sh (directly on the host if its kernel has vcan). One ctest test per
#    guest run; it fails if the gtest binary or the job fails in the guest.
vsv_add_gtest(vsv_transport_test LABEL sil
    SOURCES bus_contract_test.cpp inproc_bus_test.cpp candump_log_test.cpp
    LIBS vsv_transport)
vsv_host_flags(vsv_transport_test)
target_include_directories(vsv_transport_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

add_executable(vsv_transport_logtool logtool.cpp)
target_link_libraries(vsv_transport_logtool PRIVATE vsv_transport)
vsv_host_flags(vsv_transport_logtool)

# The logger's file read back by python-can and cantools (host; no kernel CAN needed).
add_test(NAME transport.log_read_by_python_can_and_cantools
    COMMAND sh -c "\"$1\" sample \"$2/sample.log\" \"$2/sample.json\" && \"$3\" \"$4\" --log \"$2/sample.log\" --expect \"$2/sample.json\" --check-timestamps"
            sh $<TARGET_FILE:vsv_transport_logtool> ${CMAKE_CURRENT_BINARY_DIR} ${VSV_VENV_PYTHON}
            ${CMAKE_CURRENT_SOURCE_DIR}/check_candump_log.py)
set_tests_properties(transport.log_read_by_python_can_and_cantools PROPERTIES LABELS sil TIMEOUT 60)
