# Project-wide warning and sanitizer flags, applied through an interface target so that
# third-party code found with find_package is not affected.
add_library(urabench_warnings INTERFACE)
add_library(urabench::warnings ALIAS urabench_warnings)
target_compile_options(urabench_warnings INTERFACE -Wall -Wextra -Wpedantic)
if(URABENCH_WERROR)
  target_compile_options(urabench_warnings INTERFACE -Werror)
endif()
if(URABENCH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# urabench_library(NAME SOURCES... DEPS...): a library target urabench::NAME with public
# headers under NAME/include.
function(urabench_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(urabench_${name} ${ARG_SOURCES})
  add_library(urabench::${name} ALIAS urabench_${name})
  target_include_directories(urabench_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(urabench_${name} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS} urabench::warnings)
endfunction()
