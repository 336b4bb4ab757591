# Fixed-point (vsv_law_q) images of the STM32G0B1 (Cortex-M0+), included by
# firmware/port/stm32f4/CMakeLists.txt when part = g0b1 (issue 4: the M0+ runs the fixed law).
#
#   vsv_bench_q_g0b1.elf   the fixed controller (vsv_law_q) + bench entry points
#                          (bench/vsv_bench_q.h), no float law, no float code: read by
#                          tools/mcu/{replay_check,count_instructions}.py --fixed
#
# What tools/mcu reads about these images: ${CMAKE_BINARY_DIR}/vsv_mcu_build_q.json.
if(NOT TARGET vsv_law_q)
  message(STATUS "firmware/port/stm32f4/g0b1: vsv_law_q not found, no fixed-point images")
  file(WRITE ${CMAKE_BINARY_DIR}/vsv_mcu_build_q.json
       "{\"core\": \"${VSV_MCU_CORE}\", \"part\": \"${part}\", \"law_kind\": \"fixed\", \"bench_q_elf\": \"\"}\n")
  return()
endif()

vsv_mcu_image(vsv_bench_q_${part}
    SOURCES bench/vsv_bench_q_main.c bench/vsv_bench_q.c
    LIBS vsv_law_q
    KEEP vsv_bench_q_law_init vsv_bench_q_law_step)
target_include_directories(vsv_bench_q_${part} PRIVATE bench g0b1)

file(WRITE ${CMAKE_BINARY_DIR}/vsv_mcu_build_q.json
"{\"core\": \"${VSV_MCU_CORE}\", \"part\": \"${part}\", \"law_kind\": \"fixed\",
 \"bench_q_elf\": \"${CMAKE_CURRENT_BINARY_DIR}/vsv_bench_q_${part}.elf\"}\n")
