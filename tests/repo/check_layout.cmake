# Standing rules of the source tree, checked by ctest (cmake -DROOT=<source dir> -P this file):
# no source file over 600 lines, and nothing under core/, app/, shaders/ or tests/ naming a
# path outside the repository (the real-data folder is a cache variable of the top level).
file(GLOB_RECURSE sources RELATIVE "${ROOT}"
  "${ROOT}/core/*.cpp" "${ROOT}/core/*.h" "${ROOT}/app/*.cpp" "${ROOT}/app/*.h" "${ROOT}/app/*.cmake"
  "${ROOT}/tests/*.cpp" "${ROOT}/tests/*.h" "${ROOT}/tests/*.py" "${ROOT}/tests/*.cmake" "${ROOT}/tests/*CMakeLists.txt"
  "${ROOT}/bench/*.cpp" "${ROOT}/bench/*.h" "${ROOT}/fuzz/*.cpp" "${ROOT}/fuzz/*.h"
  "${ROOT}/shaders/*" "${ROOT}/scripts/*.sh" "${ROOT}/scripts/*.py" "${ROOT}/CMakeLists.txt"
  "${ROOT}/core/CMakeLists.txt" "${ROOT}/app/CMakeLists.txt")
cmake_policy(SET CMP0007 NEW)
set(outside "\\.\\./shar" "ed")  # split so this file does not name it itself
string(CONCAT outside ${outside})
set(problems "")
foreach(rel IN LISTS sources)
  file(READ "${ROOT}/${rel}" text)
  string(REGEX MATCHALL "\n" newlines "${text}")
  list(LENGTH newlines count)
  if(count GREATER 600)
    string(APPEND problems "  ${rel}: ${count} lines (the limit is 600)\n")
  endif()
  if(rel MATCHES "^(core|app|shaders|tests)/")
    if(text MATCHES "${outside}")
      string(APPEND problems "  ${rel}: names a path outside the repository\n")
    endif()
  endif()
endforeach()
list(LENGTH sources checked)
if(problems)
  message(FATAL_ERROR "source tree rules broken:\n${problems}")
endif()
message(STATUS "${checked} source files checked: none over 600 lines, none naming a path outside the repository")
