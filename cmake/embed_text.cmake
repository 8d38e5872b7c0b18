# Writes OUT, a C++ file defining `const std::string& rtb::FUNC()` that returns the text of IN
# (FUNC defaults to default_antenna_json).
if(NOT DEFINED FUNC)
  set(FUNC default_antenna_json)
endif()
file(READ ${IN} text)
set(delim "rtbjson")
file(WRITE ${OUT} "// Generated from ${IN}; do not edit.\n#include <string>\nnamespace rtb {\nconst std::string& ${FUNC}();\nconst std::string& ${FUNC}() {\n  static const std::string text = R\"${delim}(${text})${delim}\";\n  return text;\n}\n}  // namespace rtb\n")
