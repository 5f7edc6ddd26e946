# Warnings target settings and the sanitizer option.
add_library(svo_warnings INTERFACE)
target_compile_options(svo_warnings INTERFACE
  $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion>
  $<$<BOOL:${SVO_WERROR}>:-Werror>)

if(SVO_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

function(svo_set_warnings target)
  target_link_libraries(${target} PRIVATE svo_warnings)
endfunction()
