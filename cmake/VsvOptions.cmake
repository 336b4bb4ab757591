# Compiler flags shared by the whole tree.
set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(VSV_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

# The firmware rules of DEVELOPERS.md: applied to every target under firmware/ with
# vsv_firmware_flags(<target>). -ffp-contract=off keeps float results identical between the
# host (SIL) build and the MCU build (no fused multiply-add on one side only).
set(VSV_FIRMWARE_C_FLAGS
    -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Wdouble-promotion -Wfloat-conversion
    -Wstrict-prototypes -Wmissing-prototypes -Wundef -Werror -ffp-contract=off)

function(vsv_firmware_flags target)
  target_compile_options(${target} PRIVATE ${VSV_FIRMWARE_C_FLAGS})
endfunction()

# Host C++ (plant, harness, tests).
set(VSV_HOST_CXX_FLAGS -Wall -Wextra -Wpedantic -Wshadow -Werror)
function(vsv_host_flags target)
  target_compile_options(${target} PRIVATE ${VSV_HOST_CXX_FLAGS})
endfunction()

if(VSV_SANITIZE AND NOT CMAKE_CROSSCOMPILING)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
