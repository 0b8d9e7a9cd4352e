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
# GLOBAL: platoon_add_python_module is called from other folders (examples/), which need the
# imported targets too.
find_package(Python3 COMPONENTS Interpreter Development.Module GLOBAL)
find_package(pybind11 CONFIG QUIET GLOBAL)
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "platoon: Python module not built (needs python3-dev and pybind11-dev: "
                 "scripts/install-deps.sh)")
  return()
endif()
message(STATUS "platoon: Python module for ${Python3_EXECUTABLE}")

set(PLATOON_PYTHON_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/module.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/src/columns.cpp ${CMAKE_CURRENT_SOURCE_DIR}/src/convert.cpp
    CACHE INTERNAL "")
set(PLATOON_PYTHON_FILES ${CMAKE_CURRENT_SOURCE_DIR}/platoon/__init__.py
    ${CMAKE_CURRENT_SOURCE_DIR}/platoon/plot.py ${CMAKE_CURRENT_SOURCE_DIR}/platoon/_platoon.pyi ${CMAKE_CURRENT_SOURCE_DIR}/platoon/py.typed
    CACHE INTERNAL "")

# platoon_add_python_module(target dir [sources...]): the `platoon` package in dir/platoon with
# extra sources linked in, as platoon_add_cli does for the command: a user's own trigger
# policies, claims, controller families and integrators register themselves from their files
# and appear in platoon.policies(), scenarios and verify (docs/python.md "Your own code").
function(platoon_add_python_module target dir)
  pybind11_add_module(${target} MODULE NO_EXTRAS ${PLATOON_PYTHON_SOURCES} ${ARGN})
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/python/src)
  target_link_libraries(${target} PRIVATE platoon::sweep platoon::io platoon::proofs_numeric)
  platoon_warnings(${target})
  # `import platoon` names this interpreter when NumPy is missing from the one importing it.
  target_compile_definitions(${target} PRIVATE
    "PLATOON_PYTHON_BUILT_FOR=\"${Python3_EXECUTABLE} (Python ${Python3_VERSION})\"")
  set_target_properties(${target} PROPERTIES OUTPUT_NAME _platoon
                        LIBRARY_OUTPUT_DIRECTORY ${dir}/platoon)
  foreach(f IN LISTS PLATOON_PYTHON_FILES)
    get_filename_component(name ${f} NAME)
    configure_file(${f} ${dir}/platoon/${name} COPYONLY)
  endforeach()
endfunction()

# The package in the build tree: build/<preset>/python/platoon/{__init__.py, _platoon*.so, ...},
# so `PYTHONPATH=build/release/python python3 -c "import platoon"` works without installing.
set(PLATOON_PYTHON_DIR ${PROJECT_BINARY_DIR}/python CACHE INTERNAL "")
platoon_add_python_module(platoon_python ${PLATOON_PYTHON_DIR})

# `cmake --install`: into the interpreter's site-packages for this prefix (with the default
# /usr/local on Debian, /usr/local/lib/python3.X/dist-packages, which is on sys.path).
execute_process(
  COMMAND ${Python3_EXECUTABLE} -c
          "import os, sys, sysconfig; p = sysconfig.get_path('platlib'); b = '/usr/local' if p.startswith('/usr/local/') else sys.prefix; print(os.path.relpath(p, b))"
  OUTPUT_VARIABLE _platoon_site OUTPUT_STRIP_TRAILING_WHITESPACE)
set(PLATOON_PYTHON_INSTALL_DIR ${_platoon_site} CACHE STRING
    "Where `cmake --install` puts the platoon package, relative to the prefix")
install(TARGETS platoon_python LIBRARY DESTINATION ${PLATOON_PYTHON_INSTALL_DIR}/platoon)
install(FILES ${PLATOON_PYTHON_FILES} DESTINATION ${PLATOON_PYTHON_INSTALL_DIR}/platoon)
