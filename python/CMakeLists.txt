# The Python module: `import proctex` (python/proctex/__init__.py over the pybind11 extension
# _proctex). Built into build/<preset>/python/proctex, importable with PYTHONPATH=build/<preset>/python;
# `cmake --install` puts the package into PROCTEX_PYTHON_SITE (default: Debian's dist-packages
# under the install prefix). Debian's python3 (with its NumPy) is the interpreter, never
# whatever python3 comes first on PATH.
# A sanitizer build's extension could not load into an uninstrumented interpreter.
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  message(STATUS "proctex Python module: not built with sanitizers")
  return()
endif()
if(EXISTS /usr/bin/python3 AND NOT Python_EXECUTABLE)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(Python COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG QUIET)
if(NOT pybind11_FOUND OR NOT Python_FOUND)
  message(STATUS "proctex Python module: pybind11 or python3-dev missing, not built (run scripts/setup)")
  return()
endif()

pybind11_add_module(proctex_python MODULE
  src/module.cpp
  src/arguments.cpp
  src/errors.cpp
  src/noise_bindings.cpp
  src/texture_bindings.cpp
  src/rd_bindings.cpp
  src/render_bindings.cpp
  src/synth_bindings.cpp)
set_target_properties(proctex_python PROPERTIES OUTPUT_NAME _proctex
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/proctex)
target_link_libraries(proctex_python PRIVATE proctex::render proctex::synth proctex::rd proctex::surface proctex::mesh proctex::texture
  proctex::noise proctex::image proctex::base proctex_options)
# The package's Python files beside the extension, copied when they change.
file(GLOB PROCTEX_PYTHON_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/proctex/*.py)
foreach(file ${PROCTEX_PYTHON_FILES})
  get_filename_component(name ${file} NAME)
  configure_file(${file} ${PROJECT_BINARY_DIR}/python/proctex/${name} COPYONLY)
endforeach()

set(PROCTEX_PYTHON_SITE "lib/python3/dist-packages" CACHE STRING
  "where cmake --install puts the proctex package (relative to the prefix, or absolute)")
install(TARGETS proctex_python LIBRARY DESTINATION ${PROCTEX_PYTHON_SITE}/proctex COMPONENT python)
install(FILES ${PROCTEX_PYTHON_FILES} DESTINATION ${PROCTEX_PYTHON_SITE}/proctex COMPONENT python)
# The companion files (base/companion_files.h) beside the extension, where it looks first.
install(TARGETS proctex-mesh-import RUNTIME DESTINATION ${PROCTEX_PYTHON_SITE}/proctex COMPONENT python)
install(TARGETS proctex_image_oiio LIBRARY DESTINATION ${PROCTEX_PYTHON_SITE}/proctex COMPONENT python)

if(PROCTEX_BUILD_TESTS)
  add_test(NAME python.module
    COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tests/python)
  set_tests_properties(python.module PROPERTIES LABELS quick
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PROCTEX_BINARY=$<TARGET_FILE:proctex>;PROCTEX_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endif()
