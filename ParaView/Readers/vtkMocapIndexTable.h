/**
 * @class   vtkMocapIndexTable
 * @brief   A motion index (or its derivative) as a table: a time column and one column per row.
 *
 * What goes in: the image of vtkMocapMotionIndex or vtkMocapIndexDerivative (F x R x 1, x in
 * seconds: origin + f * spacing; field data `RowNames` (R strings) and `ValueArray` (the name
 * of the point array of values; `Angle` when absent)).
 *
 * What comes out: a vtkTable of F rows: `time` (s), then one double column per index row,
 * named after it (`RightHand`, `LeftHand`, ...; `row <r>` for a row without a name), holding
 * the values in the index's unit (degrees, D, °/s, °/s²; NaN where missing). ParaView shows the
 * rows by name in the spreadsheet and as the series of a line chart. No settings.
 *
 * Errors: an input without the value array, or whose size is not F x R.
 */
#ifndef vtkMocapIndexTable_h
#define vtkMocapIndexTable_h

#include "MocapVTKParaViewReadersModule.h" // for export macro
#include "vtkTableAlgorithm.h"

class MOCAPVTKPARAVIEWREADERS_EXPORT vtkMocapIndexTable : public vtkTableAlgorithm
{
public:
  static vtkMocapIndexTable* New();
  vtkTypeMacro(vtkMocapIndexTable, vtkTableAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

protected:
  vtkMocapIndexTable() = default;
  ~vtkMocapIndexTable() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkMocapIndexTable(const vtkMocapIndexTable&) = delete;
  void operator=(const vtkMocapIndexTable&) = delete;
};

#endif
