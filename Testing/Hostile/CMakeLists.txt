# The hostile-input generator (mocap-make-hostile OUTDIR) and the test that runs every program
# over what it makes. Also built by the `fuzz` preset: its files seed the fuzzers.
add_executable(mocap-make-hostile MakeHostileFiles.cxx)
target_link_libraries(mocap-make-hostile PRIVATE
  MocapVTK::CommonCore MocapVTK::IOC3D MocapVTK::IOHDF5 hdf5::hdf5
  VTK::CommonCore VTK::CommonDataModel)
set_target_properties(mocap-make-hostile PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/Testing/bin")

if (BUILD_TESTING)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  add_test(NAME "Hostile.RunHostile"
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/RunHostile.py"
      "$<TARGET_FILE:mocap-make-hostile>" "${PROJECT_BINARY_DIR}/Testing/hostile")
  set_tests_properties("Hostile.RunHostile" PROPERTIES
    LABELS "app"
    TIMEOUT 600
    ENVIRONMENT "MOCAP_BIN_DIR=${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
endif ()
