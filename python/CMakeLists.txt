# The Python module `grasp`: the extension grasp._grasp (pybind11, over the struct
# API of grasp_core) and the pure-Python package around it, assembled in
# build/python/grasp/ so that PYTHONPATH=build/python imports it straight from
# the build. setup.py (python3 -m build --wheel) packs the same files.
pybind11_add_module(grasp_python MODULE NO_EXTRAS
  src/module.cpp src/py_plan.cpp src/py_solve.cpp)
set_target_properties(grasp_python PROPERTIES OUTPUT_NAME _grasp
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python/grasp)
target_link_libraries(grasp_python PRIVATE grasp_core nlohmann_json::nlohmann_json grasp_warnings)
foreach(f __init__.py __init__.pyi py.typed)
  configure_file(grasp/${f} ${CMAKE_BINARY_DIR}/python/grasp/${f} COPYONLY)
endforeach()
