# Proves the installed package works for a downstream project: install into a scratch prefix,
# then configure, build and run Testing/Downstream/project against it with find_package(MocapVTK),
# and import the installed Python package.
add_test(NAME "Downstream.FindPackageAndPython"
  COMMAND "${CMAKE_COMMAND}"
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/project
    -DWORK_DIR=${PROJECT_BINARY_DIR}/Testing/Temporary/downstream
    -DSAMPLE=${PROJECT_SOURCE_DIR}/Data/01_01.bvh
    -DPYTHON=${Python3_EXECUTABLE}
    -DPYTHON_DESTINATION=${MOCAP_PYTHON_DESTINATION}
    -DGENERATOR=${CMAKE_GENERATOR}
    -P "${CMAKE_CURRENT_SOURCE_DIR}/RunDownstream.cmake")
set_tests_properties("Downstream.FindPackageAndPython" PROPERTIES
  LABELS "app"
  TIMEOUT 600
  # it installs the whole build: keep other tests from writing into it meanwhile
  RUN_SERIAL TRUE)
