# Tests: GoogleTest under ctest, one folder and one label per area.
#   vsv_add_gtest(<name> LABEL <label> SOURCES <files...> LIBS <targets...>)
function(vsv_add_gtest name)
  cmake_parse_arguments(A "" "LABEL" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${A_SOURCES})
  target_link_libraries(${name} PRIVATE ${A_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
      VSV_PARAMS_DIR="${VSV_PARAMS_DIR}" VSV_SOURCE_DIR="${VSV_SOURCE_DIR}")
  gtest_discover_tests(${name} PROPERTIES LABELS ${A_LABEL} DISCOVERY_TIMEOUT 60)
endfunction()

foreach(area params plant firmware codec sil vcan cross fixed)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt")
    add_subdirectory(${area})
  endif()
endforeach()
