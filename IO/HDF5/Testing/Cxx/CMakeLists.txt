mocap_add_gtest(TestMocapHDF5Writer
  SOURCES TestMocapHDF5Writer.cxx MocapHDF5TestTakes.cxx
  LINK MocapVTK::IOHDF5 MocapVTK::CommonCore VTK::CommonDataModel hdf5::hdf5
  LABELS unit)
mocap_add_gtest(TestMocapHDF5Reader
  SOURCES TestMocapHDF5Reader.cxx MocapHDF5TestTakes.cxx
  LINK MocapVTK::IOHDF5 MocapVTK::CommonCore VTK::CommonDataModel hdf5::hdf5
  LABELS unit)
mocap_add_gtest(TestMocapHDF5Corpus
  SOURCES TestMocapHDF5Corpus.cxx MocapHDF5TestTakes.cxx
  LINK MocapVTK::IOHDF5 MocapVTK::IOBVH MocapVTK::IOC3D MocapVTK::CommonCore
    VTK::CommonDataModel hdf5::hdf5
  LABELS data)
mocap_add_gtest(TestMocapHDF5File
  SOURCES TestMocapHDF5File.cxx MocapHDF5TestTakes.cxx
  LINK MocapVTK::IOHDF5 MocapVTK::CommonCore VTK::CommonDataModel hdf5::hdf5
  LABELS unit)
