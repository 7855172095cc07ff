# Compile options every loopbench target gets through loopbench_module_options().
add_library(loopbench_options INTERFACE)
add_library(loopbench::options ALIAS loopbench_options)
target_compile_options(loopbench_options INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast -Wcast-align
  -Woverloaded-virtual -Wconversion -Wno-sign-conversion
  # Determinism: no fused multiply-add contraction, no fast-math (house style 4.8).
  -ffp-contract=off -fno-fast-math)
if(LOOPBENCH_WERROR)
  target_compile_options(loopbench_options INTERFACE -Werror)
  # GCC 12 at -O3 reports false -Wmaybe-uninitialized and -Wrestrict inside libstdc++'s
  # std::string (GCC bugs 105329, 105651): they stay warnings in Release, not errors.
  target_compile_options(loopbench_options INTERFACE
    $<$<AND:$<CXX_COMPILER_ID:GNU>,$<CONFIG:Release>>:-Wno-error=maybe-uninitialized;-Wno-error=restrict>)
endif()
if(LOOPBENCH_SANITIZE)
  target_compile_options(loopbench_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer)
  target_link_options(loopbench_options INTERFACE -fsanitize=address,undefined)
endif()

# loopbench_add_module(<name> SOURCES ... DEPS ...): a static library with public headers in
# <name>/include and private sources in <name>/src.
function(loopbench_add_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(loopbench_${name} STATIC ${ARG_SOURCES})
  add_library(loopbench::${name} ALIAS loopbench_${name})
  target_include_directories(loopbench_${name}
    PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(loopbench_${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE loopbench::options ${ARG_PRIVATE_DEPS})
  set_target_properties(loopbench_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()
