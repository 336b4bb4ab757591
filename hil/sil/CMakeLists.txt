# Lockstep SIL: runner, nodes of the in-process bus, metrics, traces, the vsv-sil CLI.
add_library(vsv_sil STATIC
  src/metrics.cpp
  src/trace.cpp
)
target_include_directories(vsv_sil PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vsv_sil PUBLIC nlohmann_json::nlohmann_json)
vsv_host_flags(vsv_sil)
