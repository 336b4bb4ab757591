# Firmware float-law tests (label firmware).
add_library(vsv_fw_closed_loop STATIC closed_loop.cpp)
target_link_libraries(vsv_fw_closed_loop PUBLIC vsv_law vsv_controller_config vsv_plant)
target_compile_definitions(vsv_fw_closed_loop PRIVATE VSV_PARAMS_DIR="${VSV_PARAMS_DIR}")
vsv_host_flags(vsv_fw_closed_loop)

add_executable(vsv_law_report law_report.cpp)
target_link_libraries(vsv_law_report PRIVATE vsv_fw_closed_loop)
vsv_host_flags(vsv_law_report)

foreach(t test_law_blocks test_law_poles test_law_config test_law_closed_loop test_law_tick)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${t}.cpp)
    vsv_add_gtest(${t} LABEL firmware SOURCES ${t}.cpp
                  LIBS vsv_law vsv_fw_closed_loop vsv_controller_config Eigen3::Eigen)
    vsv_host_flags(${t})
  endif()
endforeach()
