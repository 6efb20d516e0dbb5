# Optional parts that need a heavy library (LibTorch, OMPL) are built as shared modules that the
# programs load on first use (core/include/urabench/core/module.hpp), so that no process loads a
# library it does not need: the `urabench` executable links neither LibTorch nor OMPL.
#
# Modules go beside the urabench executable (the first place the loader looks after
# $URABENCH_MODULE_DIR); test and benchmark binaries find them there too, through the directory
# compiled into urabench::core. The target `urabench_modules` builds them all.
set(URABENCH_MODULE_OUTPUT_DIR ${PROJECT_BINARY_DIR}/harness)
# A module is refused unless it was built for the same version and configuration as the program.
set(URABENCH_MODULE_ABI
    "urabench ${PROJECT_VERSION} ${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION} ${CMAKE_BUILD_TYPE} sanitize=${URABENCH_SANITIZE}")
add_custom_target(urabench_modules)

# Static libraries that modules carry a copy of must be position-independent; no semantic
# interposition keeps their code as the executable's would be (calls between their functions
# may be inlined), since nothing interposes them.
function(urabench_position_independent target)
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_compile_options(${target} PRIVATE -fno-semantic-interposition)
endfunction()

# urabench_module(NAME SOURCES... DEPS...): a MODULE library NAME.so whose only exported symbols
# are its URABENCH_MODULE_ENTRY functions; the static libraries in DEPS are linked into it and
# stay hidden (-Wl,--exclude-libs,ALL), so the module never interposes the host's copies.
function(urabench_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(${name} MODULE ${ARG_SOURCES})
  set_target_properties(${name} PROPERTIES
    PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${URABENCH_MODULE_OUTPUT_DIR}
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  target_compile_definitions(${name} PRIVATE URABENCH_MODULE_ABI="${URABENCH_MODULE_ABI}")
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} urabench::warnings)
  target_link_options(${name} PRIVATE -Wl,--exclude-libs,ALL)
  if(NOT URABENCH_SANITIZE AND NOT URABENCH_FUZZ)
    # Every symbol resolved when the module is linked, not when it is loaded. (Sanitizer runtimes
    # live in the executable, so sanitized modules have undefined references by design.)
    target_link_options(${name} PRIVATE -Wl,--no-undefined)
  endif()
  add_dependencies(urabench_modules ${name})
endfunction()
