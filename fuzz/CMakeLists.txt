# libFuzzer targets for every parser of user input (configure with the `fuzz` preset: clang,
# -fsanitize=fuzzer-no-link,address,undefined on the libraries). scripts/fuzz.sh builds and runs them.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "URABENCH_FUZZ needs clang (libFuzzer): configure with the `fuzz` preset")
endif()

# urabench_fuzzer(NAME SOURCE DEPS...): NAME_fuzzer, seeded from corpus/NAME.
function(urabench_fuzzer name source)
  add_executable(${name}_fuzzer ${source})
  target_include_directories(${name}_fuzzer PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name}_fuzzer PRIVATE ${ARGN} urabench::warnings)
  target_link_options(${name}_fuzzer PRIVATE -fsanitize=fuzzer)
endfunction()

urabench_fuzzer(npy npy_fuzzer.cpp urabench::core)
urabench_fuzzer(problems_csv problems_csv_fuzzer.cpp urabench::datasets)
urabench_fuzzer(config config_fuzzer.cpp urabench::harness)
urabench_fuzzer(map_loader map_loader_fuzzer.cpp urabench::core)
urabench_fuzzer(movingai_map movingai_map_fuzzer.cpp urabench::datasets)
urabench_fuzzer(movingai_scen movingai_scen_fuzzer.cpp urabench::datasets)
# Differential: libpng directly against OpenCV's decoder, which only this target links.
urabench_fuzzer(png png_fuzzer.cpp urabench::core opencv_imgcodecs)
