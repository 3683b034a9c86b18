set(classes
  vtkMocapConcatenateTakes
  vtkMocapEditFilter
  vtkMocapEditList
  vtkMocapExtractFrames
  vtkMocapFrameRangeFilter
  vtkMocapInsertTake
  vtkMocapRemoveFrames
  vtkMocapResample)

set(nowrap_classes
  MocapEditKernels
  MocapTakeSplice)

set(private_classes
  MocapEditInformation)

vtk_module_add_module(MocapVTK::FiltersEditing
  CLASSES ${classes}
  NOWRAP_CLASSES ${nowrap_classes}
  PRIVATE_CLASSES ${private_classes})
