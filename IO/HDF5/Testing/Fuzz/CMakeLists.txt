mocap_add_fuzzer(FuzzMocapHDF5Reader
  SOURCES FuzzMocapHDF5Reader.cxx
  LINK MocapVTK::IOHDF5 MocapVTK::CommonCore VTK::CommonCore VTK::CommonDataModel)
