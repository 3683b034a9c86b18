# Built only by the ParaView plugin (ParaView/Plugin), against ParaView's VTK.
vtk_module_add_module(MocapVTK::ParaViewReaders
  CLASSES vtkMocapAnimatedTakeReader vtkMocapIndexTable)
