/**
 * @class   vtkMocapOpenSimSTOReader
 * @brief   Reads an OpenSim storage (.sto) table of quaternions (OpenSense IMU orientations)
 *          or of 3-vectors into a take.
 *
 * In: an OpenSim storage file, version 1 or 3: header lines up to `endheader` (`DataRate=`,
 * `DataType=Quaternion` or `Vec3`, others kept), a tab-separated column row starting with
 * `time`, then one row per time, each cell `w,x,y,z` (a quaternion) or `x,y,z`. A cell that is
 * empty, one NaN, or holds a NaN is a missing sample. Without a DataType line the first cell
 * decides. Tables of plain numbers (DataType=double) are refused with a message.
 *
 * Out: a take (see vtkMocapTake), one joint per column (an IMU), no parents. A quaternion
 * table has `Orientation` (w, x, y, z, normalized) but no measured positions: every point is
 * NaN, and Valid is 1 where the quaternion is present, 0 where it is missing, so that
 * orientation filters see which samples were measured; `MeasuredQuantities` = "Orientation"
 * tells position filters that there are no positions (Documentation/SensorTable.md). A Vec3
 * table is a marker-like take (no Orientation, `MeasuredQuantities` = "Position").
 * FrameRate = DataRate (or from the times, with a warning), StartTime = the first time, Units
 * from a `Units=` header line ("" otherwise), `FrameTimes` as read, `STO:<key>` for each
 * header line, `SourceFormat` "OpenSimSTO".
 *
 * Settings (vtkMocapTakeReader): FileName (default none); OutputUnits (default "";
 * converting needs a `Units=` header line, as for every reader).
 */
#ifndef vtkMocapOpenSimSTOReader_h
#define vtkMocapOpenSimSTOReader_h

#include "MocapVTKIOSensorTableModule.h" // for export macro
#include "vtkMocapSensorTableReader.h"

class MOCAPVTKIOSENSORTABLE_EXPORT vtkMocapOpenSimSTOReader : public vtkMocapSensorTableReader
{
public:
  static vtkMocapOpenSimSTOReader* New();
  vtkTypeMacro(vtkMocapOpenSimSTOReader, vtkMocapSensorTableReader);
  void PrintSelf(ostream& os, vtkIndent indent) override;

protected:
  vtkMocapOpenSimSTOReader() = default;
  ~vtkMocapOpenSimSTOReader() override = default;

  bool ParseBuffer(const char* data, std::size_t size, mocap::sensors::Table& table,
    std::string& error, std::vector<std::string>& warnings,
    const std::function<void(double)>& progress) override;
  const char* GetFormatName() override { return "OpenSimSTO"; }
  const char* GetMetadataPrefix() override { return "STO:"; }

private:
  vtkMocapOpenSimSTOReader(const vtkMocapOpenSimSTOReader&) = delete;
  void operator=(const vtkMocapOpenSimSTOReader&) = delete;
};

#endif
