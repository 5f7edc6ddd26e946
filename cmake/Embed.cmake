# svo_embed_text(input output symbol): compiles a text file into a C++ string constant
# `extern const char* const symbol;` so the program carries it without the source tree.
function(svo_embed_text input output symbol)
  add_custom_command(
    OUTPUT ${output}
    COMMAND ${CMAKE_COMMAND} -DINPUT=${input} -DOUTPUT=${output} -DSYMBOL=${symbol}
            -P ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/EmbedScript.cmake
    DEPENDS ${input} ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/EmbedScript.cmake
    COMMENT "Embedding ${input}"
    VERBATIM)
endfunction()
