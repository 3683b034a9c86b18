mocap_add_gtest(TestMocapSensorTableReader
  SOURCES TestMocapSensorTableReader.cxx
  LINK MocapVTK::IOSensorTable MocapVTK::CommonCore
  LABELS data)
mocap_add_gtest(TestMocapOpenSimSTOReader
  SOURCES TestMocapOpenSimSTOReader.cxx
  LINK MocapVTK::IOSensorTable MocapVTK::CommonCore
  LABELS data)

# The generator of Data/sensors-cmu-01_01.csv (see Data/README-sensor-example.md), and the test
# that regenerating it from the corpus gives the shipped file byte for byte.
add_library(MocapSensorExample STATIC MocapSensorExample.cxx)
target_link_libraries(MocapSensorExample PUBLIC MocapVTK::IOSensorTable MocapVTK::IOBVH
  MocapVTK::CommonCore)
# Its header for the other tests that make the example table (TestMocapBodyFunctional).
target_include_directories(MocapSensorExample PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
add_executable(mocap-make-sensor-example MakeSensorExample.cxx)
target_link_libraries(mocap-make-sensor-example PRIVATE MocapSensorExample)
# A test tool, not a user program: it goes beside the tests, not in bin/ with the programs.
set_target_properties(mocap-make-sensor-example PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/Testing/bin")
mocap_add_gtest(TestMocapSensorTableExample
  SOURCES TestMocapSensorTableExample.cxx
  LINK MocapSensorExample MocapVTK::IOSensorTable MocapVTK::CommonCore
  LABELS data)
