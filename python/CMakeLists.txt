# The Python module `platoon` (docs/python.md): pybind11 over the C++ libraries, built by default
# when Python 3 (with its headers) and pybind11 are found; -DPLATOON_PYTHON=OFF skips it.
option(PLATOON_PYTHON "Build the Python module (pybind11)" ON)
if(NOT PLATOON_PYTHON)
  return()
endif()
if(PLATOON_SANITIZE OR PLATOON_FUZZ)
  # A sanitized extension would need the sanitizer runtime preloaded into the interpreter.
  message(STATUS "platoon: Python module skipped in a sanitizer or fuzz build")
  return()
endif()

# The interpreter: the one named by -DPython3_EXECUTABLE, else the first python3 that can
# import NumPy (install-deps installs Debian's python3-numpy for /usr/bin/python3; a pyenv or
# venv python3 earlier on PATH may lack it).
if(NOT Python3_EXECUTABLE)
  find_program(_platoon_path_python python3)
  foreach(candidate IN ITEMS ${_platoon_path_python} /usr/bin/python3)
    if(EXISTS "${candidate}")
      execute_process(COMMAND ${candidate} -c "import numpy" RESULT_VARIABLE _numpy_missing
                      OUTPUT_QUIET ERROR_QUIET)
      if(NOT _numpy_missing)
        set(Python3_EXECUTABLE ${candidate} CACHE FILEPATH "Python for the platoon module")
        break()
      endif()
    endif()
  endforeach()
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG QUIET)
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "platoon: Python module not built (needs python3-dev and pybind11-dev: "
                 "scripts/install-deps.sh)")
  return()
endif()
message(STATUS "platoon: Python module for ${Python3_EXECUTABLE}")

pybind11_add_module(platoon_python MODULE NO_EXTRAS src/module.cpp src/columns.cpp src/convert.cpp)
target_link_libraries(platoon_python PRIVATE platoon::sweep platoon::io platoon::proofs_numeric)
platoon_warnings(platoon_python)
# The package in the build tree: build/<preset>/python/platoon/{__init__.py, _platoon*.so, ...},
# so `PYTHONPATH=build/release/python python3 -c "import platoon"` works without installing.
set(PLATOON_PYTHON_DIR ${PROJECT_BINARY_DIR}/python CACHE INTERNAL "")
set_target_properties(platoon_python PROPERTIES OUTPUT_NAME _platoon
                      LIBRARY_OUTPUT_DIRECTORY ${PLATOON_PYTHON_DIR}/platoon)
set(_platoon_py_files platoon/__init__.py platoon/_platoon.pyi platoon/py.typed)
foreach(f IN LISTS _platoon_py_files)
  configure_file(${f} ${PLATOON_PYTHON_DIR}/${f} COPYONLY)
endforeach()

# `cmake --install`: into the interpreter's site-packages for this prefix (with the default
# /usr/local on Debian, /usr/local/lib/python3.X/dist-packages, which is on sys.path).
execute_process(
  COMMAND ${Python3_EXECUTABLE} -c
          "import os, sys, sysconfig; p = sysconfig.get_path('platlib'); b = '/usr/local' if p.startswith('/usr/local/') else sys.prefix; print(os.path.relpath(p, b))"
  OUTPUT_VARIABLE _platoon_site OUTPUT_STRIP_TRAILING_WHITESPACE)
set(PLATOON_PYTHON_INSTALL_DIR ${_platoon_site} CACHE STRING
    "Where `cmake --install` puts the platoon package, relative to the prefix")
install(TARGETS platoon_python LIBRARY DESTINATION ${PLATOON_PYTHON_INSTALL_DIR}/platoon)
install(FILES ${_platoon_py_files} DESTINATION ${PLATOON_PYTHON_INSTALL_DIR}/platoon)
