file(READ ${INPUT} content HEX)
string(REGEX REPLACE "([0-9a-f][0-9a-f])" "0x\\1," bytes "${content}")
file(WRITE ${OUTPUT} "// Generated from ${INPUT}; do not edit.\n"
  "namespace { const char data[] = {${bytes} 0x00}; }\n"
  "extern const char* const ${SYMBOL};\n"
  "const char* const ${SYMBOL} = data;\n")
