# Writes OUT, a C++ file defining page_html() as the bytes of IN.
file(READ "${IN}" hex HEX)
string(LENGTH "${hex}" n)
string(REGEX REPLACE "([0-9a-f][0-9a-f])" "0x\\1," bytes "${hex}")
file(WRITE "${OUT}" "// Generated from ${IN} by embed_page.cmake.\n#include \"page.hpp\"\n\n"
  "namespace alphanav::components::foxglove_server {\nnamespace {\nconst unsigned char kPage[] = {${bytes}0};\n}  // namespace\n"
  "std::string_view page_html() {\n  return {reinterpret_cast<const char*>(kPage), sizeof kPage - 1};\n}\n"
  "}  // namespace alphanav::components::foxglove_server\n")
