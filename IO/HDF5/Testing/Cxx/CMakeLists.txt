mocap_add_gtest(TestMocapHDF5Writer
  SOURCES TestMocapHDF5Writer.cxx MocapHDF5TestTakes.cxx
  LINK MocapVTK::IOHDF5 MocapVTK::IOBVH MocapVTK::CommonCore VTK::CommonDataModel hdf5::hdf5
  LABELS unit)
mocap_add_gtest(TestMocapHDF5Reader
  SOURCES TestMocapHDF5Reader.cxx MocapHDF5TestTakes.cxx
  LINK MocapVTK::IOHDF5 MocapVTK::IOBVH MocapVTK::CommonCore VTK::CommonDataModel hdf5::hdf5
  LABELS unit)
# The committed small files (a 30-frame BVH and the .h5 the format 1.0 writer made of it).
foreach (test_target IN ITEMS TestMocapHDF5Writer TestMocapHDF5Reader)
  if (TARGET ${test_target})
    target_compile_definitions(${test_target} PRIVATE
      MOCAP_HDF5_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/../Data")
  endif ()
endforeach ()
mocap_add_gtest(TestMocapHDF5Corpus
  SOURCES TestMocapHDF5Corpus.cxx MocapHDF5TestTakes.cxx
  LINK MocapVTK::IOHDF5 MocapVTK::IOBVH MocapVTK::IOC3D MocapVTK::CommonCore
    VTK::CommonDataModel hdf5::hdf5
  LABELS data)
mocap_add_gtest(TestMocapHDF5File
  SOURCES TestMocapHDF5File.cxx MocapHDF5TestTakes.cxx
  LINK MocapVTK::IOHDF5 MocapVTK::CommonCore VTK::CommonDataModel hdf5::hdf5
  LABELS unit)
