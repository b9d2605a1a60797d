# cmake -DIN=file -DOUT=file.inc -P embed_text.cmake
# Writes IN as a C++ raw string literal, to be #included where a const char* is initialized.
file(READ ${IN} content)
file(WRITE ${OUT} "R\"csembed(${content})csembed\"\n")
