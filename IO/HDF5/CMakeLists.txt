set(classes
  vtkMocapHDF5Reader
  vtkMocapHDF5Writer)

# The HDF5 kernel: plain buffers in and out, HDF5 errors turned into sentences.
set(nowrap_classes
  MocapHDF5File)

# Format 1.1's points and orientations recomputed by the BVH reader's forward kinematics.
set(private_classes
  MocapHDF5Kinematics)

vtk_module_add_module(MocapVTK::IOHDF5
  CLASSES ${classes}
  NOWRAP_CLASSES ${nowrap_classes}
  PRIVATE_CLASSES ${private_classes})
vtk_module_include(MocapVTK::IOHDF5 PRIVATE ${HDF5_INCLUDE_DIRS})
vtk_module_link(MocapVTK::IOHDF5 PRIVATE hdf5::hdf5)
# zlib and threads: large datasets are deflated on all cores (WriteFilteredChunks).
find_package(ZLIB REQUIRED)
find_package(Threads REQUIRED)
vtk_module_link(MocapVTK::IOHDF5 PRIVATE ZLIB::ZLIB Threads::Threads)
