# The `arcverify` Python package (pybind11; the top CMakeLists.txt adds this folder when pybind11
# is found). Built into build/python/arcverify/ (its .py files and the compiled core _core), so
# that PYTHONPATH=build/python finds it; `cmake --install` puts the package in
# ARCVERIFY_PYTHON_INSTALL_DIR under the prefix.
#
# The default of that directory is where Debian's python3 looks: lib/python3/dist-packages
# under /usr, lib/python3.X/dist-packages under any other prefix (/usr/local: found with no
# PYTHONPATH; elsewhere PYTHONPATH=PREFIX/lib/python3.X/dist-packages).
set(ARCVERIFY_PYTHON_PACKAGE ${CMAKE_BINARY_DIR}/python/arcverify)

pybind11_add_module(arcverify_python_core MODULE NO_EXTRAS
  src/module.cpp
  src/json_to_python.cpp
  src/run_frames.cpp)
target_link_libraries(arcverify_python_core PRIVATE arcverify::cli arcverify::history fmt::fmt
                                                    arcverify_warnings)
set_target_properties(arcverify_python_core PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${ARCVERIFY_PYTHON_PACKAGE})

set(ARCVERIFY_PYTHON_SOURCES arcverify/__init__.py arcverify/candidate.py)
foreach(f ${ARCVERIFY_PYTHON_SOURCES})
  configure_file(${f} ${CMAKE_BINARY_DIR}/python/${f} COPYONLY)
endforeach()

if(NOT DEFINED ARCVERIFY_PYTHON_INSTALL_DIR)
  if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
    set(python_dir lib/python3/dist-packages)
  else()
    set(python_dir lib/python${PYTHON_VERSION_MAJOR}.${PYTHON_VERSION_MINOR}/dist-packages)
  endif()
  set(ARCVERIFY_PYTHON_INSTALL_DIR ${python_dir} CACHE STRING
      "Where cmake --install puts the arcverify Python package, relative to the prefix")
endif()
install(TARGETS arcverify_python_core LIBRARY DESTINATION ${ARCVERIFY_PYTHON_INSTALL_DIR}/arcverify)
install(FILES ${ARCVERIFY_PYTHON_SOURCES} DESTINATION ${ARCVERIFY_PYTHON_INSTALL_DIR}/arcverify)
