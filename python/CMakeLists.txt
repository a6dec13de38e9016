# The Python package `tripodyn` (tripodyn/*.py) and one compiled module a
# bundled model (tripodyn_model_<name>, cmake/TripodynPython.cmake), all in
# ${PROJECT_BINARY_DIR}/python/tripodyn: PYTHONPATH=build/python imports it
# from the build tree; `cmake --install` puts it where python3 finds it.
tripodyn_find_python()
message(STATUS "tripodyn Python bindings: ${Python3_EXECUTABLE} (Python ${Python3_VERSION})")

set(TRIPODYN_PYTHON_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/tripodyn)
set(TRIPODYN_PYTHON_PACKAGE_DIR ${TRIPODYN_PYTHON_PACKAGE_DIR} PARENT_SCOPE)
file(GLOB package_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tripodyn/*.py)
foreach(source ${package_sources})
  get_filename_component(file_name ${source} NAME)
  configure_file(${source} ${TRIPODYN_PYTHON_PACKAGE_DIR}/${file_name} COPYONLY)
endforeach()

# The analyses each bundled model can use (one passive coordinate: the phase portrait and the push; tripod15's
# coordinates and feet: the three-leg stance and the kick-and-swing gait), so that no module parses the headers of the others
set(analyses_leg3 NONE)
set(analyses_tripod12 NONE)
set(analyses_pendulum2 phase_portrait push)
set(analyses_semisimple phase_portrait push)
set(analyses_tripod15 three_leg gait)
set(analyses_tripod15_rt three_leg gait)
set(TRIPODYN_PYTHON_MODULES "")
foreach(model ${TRIPODYN_BUILT_MODELS} tripod15_rt)
  set(analyses "")
  if(DEFINED analyses_${model})
    set(analyses ANALYSES ${analyses_${model}})
  endif()
  tripodyn_add_python_module(tripodyn_python_${model}
    MODEL_TARGET tripodyn_model_${model} NAME ${model} OUTPUT_DIR ${TRIPODYN_PYTHON_PACKAGE_DIR} ${analyses})
  target_compile_options(tripodyn_python_${model} PRIVATE -Wall -Wextra)
  # view()'s three.js, as the CLI's (runtime/cli/CMakeLists.txt)
  if(TRIPODYN_THREE_JS_DIR)
    target_compile_definitions(tripodyn_python_${model} PRIVATE TRIPODYN_THREE_JS_DIR="${TRIPODYN_THREE_JS_DIR}")
  endif()
  list(APPEND TRIPODYN_PYTHON_MODULES tripodyn_python_${model})
endforeach()
set(TRIPODYN_PYTHON_MODULES ${TRIPODYN_PYTHON_MODULES} PARENT_SCOPE)

# lib/python3.X/dist-packages on Debian (where its python3 looks under /usr/local and /usr), site-packages elsewhere
execute_process(COMMAND "${Python3_EXECUTABLE}" -c
  "import sysconfig; v = sysconfig.get_python_version(); p = sysconfig.get_path('platlib'); print(f'lib/python{v}/' + ('dist-packages' if 'dist-packages' in p else 'site-packages'))"
  OUTPUT_VARIABLE default_python_dir OUTPUT_STRIP_TRAILING_WHITESPACE)
set(TRIPODYN_PYTHON_INSTALL_DIR "${default_python_dir}" CACHE STRING
    "Where `cmake --install` puts the Python package tripodyn, relative to the prefix")
set(TRIPODYN_PYTHON_INSTALL_DIR ${TRIPODYN_PYTHON_INSTALL_DIR} PARENT_SCOPE)
install(FILES ${package_sources} DESTINATION ${TRIPODYN_PYTHON_INSTALL_DIR}/tripodyn)
install(TARGETS ${TRIPODYN_PYTHON_MODULES} LIBRARY DESTINATION ${TRIPODYN_PYTHON_INSTALL_DIR}/tripodyn)
