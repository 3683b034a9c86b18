mocap_add_gtest(TestMocapCSVWriter
  SOURCES TestMocapCSVWriter.cxx
  LINK MocapVTK::IOCSV MocapVTK::IOSensorTable MocapVTK::CommonCore
  LABELS unit)
