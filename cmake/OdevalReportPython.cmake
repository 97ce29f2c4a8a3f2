# Finds a Python interpreter that can import matplotlib and numpy, for the
# report. The python3 first on PATH may lack them (a pyenv or venv build,
# while Debian's python3-matplotlib lives in /usr/bin/python3), so every
# candidate is checked by importing, not by name.
# Sets ODEVAL_PYTHON (empty when none fits) and ODEVAL_PYTHON_STATUS.
set(ODEVAL_PYTHON "" CACHE FILEPATH "Python interpreter for the report (must import matplotlib and numpy)")
set(_candidates "${ODEVAL_PYTHON}")
find_program(_path_python3 NAMES python3 NO_CACHE)
list(APPEND _candidates "${_path_python3}" /usr/bin/python3 /usr/local/bin/python3)
list(REMOVE_DUPLICATES _candidates)
set(_tried "")
set(_found "")
foreach(candidate IN LISTS _candidates)
  if(candidate STREQUAL "" OR NOT EXISTS "${candidate}")
    continue()
  endif()
  execute_process(COMMAND "${candidate}" -c "import matplotlib, numpy"
                  RESULT_VARIABLE _status OUTPUT_QUIET ERROR_QUIET)
  if(_status EQUAL 0)
    set(_found "${candidate}")
    break()
  endif()
  list(APPEND _tried "${candidate}")
endforeach()
if(_found)
  set(ODEVAL_PYTHON "${_found}" CACHE FILEPATH "Python interpreter for the report" FORCE)
  set(ODEVAL_PYTHON_STATUS "using ${_found}")
  if(_tried)
    message(STATUS "odeval report: using ${_found} (cannot import matplotlib and numpy: ${_tried})")
  else()
    message(STATUS "odeval report: using ${_found}")
  endif()
else()
  set(ODEVAL_PYTHON "" CACHE FILEPATH "Python interpreter for the report" FORCE)
  string(REPLACE ";" ", " _tried_text "${_tried}")
  set(ODEVAL_PYTHON_STATUS
      "no Python interpreter that imports matplotlib and numpy was found (tried: ${_tried_text}); install python3-matplotlib and python3-numpy, or set -DODEVAL_PYTHON=/path/to/python3")
  message(WARNING "odeval report: ${ODEVAL_PYTHON_STATUS}. Studies still write their tables; the report is skipped.")
endif()
