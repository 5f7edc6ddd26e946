# Warnings target settings and the sanitizer option.
add_library(svo_warnings INTERFACE)
target_compile_options(svo_warnings INTERFACE
  $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion>
  $<$<BOOL:${SVO_WERROR}>:-Werror>)
# GCC 12 (Debian 12's compiler) at -O3, the Release build's level, reports a false -Wrestrict
# overlap inside libstdc++ for every `"text" + std::string(...)` (a memcpy "accessing
# 9223372036854775810 or more bytes"), which with -Werror stops the build (scripts/gpu-bench.sh
# builds Release). The warning is off for GCC before 13 only (README, "Build options").
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(svo_warnings INTERFACE $<$<COMPILE_LANGUAGE:CXX>:-Wno-restrict>)
endif()

if(SVO_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

function(svo_set_warnings target)
  target_link_libraries(${target} PRIVATE svo_warnings)
endfunction()
