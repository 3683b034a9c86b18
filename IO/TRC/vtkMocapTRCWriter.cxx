#include "vtkMocapTRCWriter.h"

#include "MocapAtomicFile.h"
#include "MocapTRCFormat.h"
#include "MocapTakeArrays.h"
#include "MocapTakeView.h"
#include "vtkMocapTake.h"

#include "vtkDataArray.h"
#include "vtkErrorCode.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

#include <cmath>
#include <fstream>

vtkStandardNewMacro(vtkMocapTRCWriter);

vtkMocapTRCWriter::~vtkMocapTRCWriter()
{
  this->SetFileName(nullptr);
}

void vtkMocapTRCWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
}

vtkPolyData* vtkMocapTRCWriter::GetInput()
{
  return vtkPolyData::SafeDownCast(this->Superclass::GetInput());
}

int vtkMocapTRCWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

namespace
{
std::vector<std::string> Strings(vtkFieldData* fd, const char* name)
{
  std::vector<std::string> out;
  auto* a = vtkStringArray::SafeDownCast(fd->GetAbstractArray(name));
  for (vtkIdType i = 0; a && i < a->GetNumberOfValues(); ++i)
  {
    out.push_back(a->GetValue(i));
  }
  return out;
}

// A per-frame array of field data with exactly `frames` finite values, or empty.
std::vector<double> PerFrame(vtkFieldData* fd, const char* name, vtkIdType frames)
{
  std::vector<double> out;
  auto* a = vtkDataArray::SafeDownCast(fd->GetAbstractArray(name));
  if (!a || a->GetNumberOfTuples() != frames || a->GetNumberOfComponents() != 1)
  {
    return out;
  }
  for (vtkIdType f = 0; f < frames; ++f)
  {
    const double v = a->GetTuple1(f);
    if (!std::isfinite(v))
    {
      return std::vector<double>();
    }
    out.push_back(v);
  }
  return out;
}
} // namespace

void vtkMocapTRCWriter::WriteData()
{
  this->SetErrorCode(vtkErrorCode::NoError);
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro("No FileName was set.");
    this->SetErrorCode(vtkErrorCode::NoFileNameError);
    return;
  }
  const std::string target = this->FileName;
  vtkPolyData* take = this->GetInput();
  mocap::TakeView view;
  std::string error;
  if (!take || !view.Bind(take, error))
  {
    vtkErrorMacro("Cannot write TRC file " << target << ": the input is not a take ("
                                           << (take ? error : "no input") << ")");
    this->SetErrorCode(vtkErrorCode::UnknownError);
    return;
  }
  const vtkIdType F = view.Frames();
  const int M = view.Joints();
  vtkFieldData* fd = take->GetFieldData();

  mocap::trc::Table t;
  t.DataRate = view.FrameRate();
  t.CameraRate = vtkMocapTake::GetFieldDouble(fd, "CameraRate", 0.0);
  t.Units = vtkMocapTake::GetUnits(take);
  t.PathFileType = Strings(fd, "TRC:PathFileType");
  const auto keys = Strings(fd, "TRC:HeaderKeys");
  const auto values = Strings(fd, "TRC:HeaderValues");
  for (size_t i = 0; i < keys.size() && keys.size() == values.size(); ++i)
  {
    t.Header.push_back({ keys[i], values[i] });
  }
  t.CRLF = vtkMocapTake::GetFieldString(fd, "TRC:LineEnding") == "CRLF";
  for (int m = 0; m < M; ++m)
  {
    const std::string& name = view.JointNames()[m];
    t.MarkerNames.push_back(name.empty() ? "M" + std::to_string(m + 1) : name);
  }
  t.FrameNumbers = PerFrame(fd, "FrameNumbers", F);
  t.Times = PerFrame(fd, "FrameTimes", F);
  if (t.FrameNumbers.empty() || t.Times.empty())
  {
    // not (or no longer) the rows of a TRC file: number and time them from the take
    t.FrameNumbers.clear();
    t.Times.clear();
    for (vtkIdType f = 0; f < F; ++f)
    {
      t.FrameNumbers.push_back(static_cast<double>(f + 1));
      t.Times.push_back(view.FrameTime(f));
    }
  }
  const auto positions = view.Positions();
  t.Coordinates.assign(positions.data(), positions.data() + 3 * view.Samples());
  t.Valid.assign(view.Valid(), view.Valid() + view.Samples());
  if (auto* blank = vtkDataArray::SafeDownCast(fd->GetAbstractArray("TRC:BlankSamples")))
  {
    for (vtkIdType i = 0; i < blank->GetNumberOfTuples(); ++i)
    {
      t.BlankSamples.push_back(static_cast<std::int64_t>(blank->GetTuple1(i)));
    }
  }
  this->UpdateProgress(0.2);
  const std::string text = mocap::trc::Format(t, target, error);
  if (text.empty())
  {
    vtkErrorMacro("Cannot write TRC file " << target << ": " << error);
    this->SetErrorCode(vtkErrorCode::UnknownError);
    return;
  }
  this->UpdateProgress(0.8);

  // beside the target, then renamed over it: never a half-written file
  const bool written = mocap::WriteStreamAtomically(
    target,
    [&text](std::ostream& out, std::string&) {
      out.write(text.data(), static_cast<std::streamsize>(text.size()));
      return true;
    },
    error);
  if (!written)
  {
    vtkErrorMacro("Cannot write TRC file " << target << ": " << error);
    this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
    return;
  }
  this->UpdateProgress(1.0);
}
