# Python tests: run with /usr/bin/python3 against the build tree's mocapvtk package.
if (NOT MOCAP_WRAP_PYTHON)
  return ()
endif ()
foreach (test_name IN ITEMS TestMocapPythonPipeline TestMocapPythonDatabase TestMocapPythonHDF5)
  add_test(NAME "Python.${test_name}"
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/${test_name}.py")
  set_tests_properties("Python.${test_name}" PROPERTIES
    LABELS "python"
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/${MOCAP_PYTHON_DESTINATION};MOCAP_DATA_DIR=${MOCAP_DATA_DIR};MOCAP_SOURCE_DIR=${PROJECT_SOURCE_DIR};MOCAP_TEMP_DIR=${PROJECT_BINARY_DIR}/Testing/Temporary")
endforeach ()
