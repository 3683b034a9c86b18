#include "vtkMocapC3DWriter.h"

#include "MocapAtomicFile.h"
#include "MocapC3DFieldData.h"
#include "MocapC3DFile.h"
#include "MocapTakeArrays.h"
#include "MocapTakeView.h"
#include "MocapTextLines.h"
#include "vtkMocapTake.h"

#include "vtkAlgorithmOutput.h"
#include "vtkDataArray.h"
#include "vtkErrorCode.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

vtkStandardNewMacro(vtkMocapC3DWriter);

namespace
{
using mocap::c3d::File;
using mocap::c3d::Record;

// Set a one-value numeric parameter, keeping its stored type and shape where they can hold it.
void SetNumber(File& file, const char* group, const char* name, double value, int type)
{
  Record& r = file.Ensure(group, name);
  if (r.Type == type && r.Count() == 1 && r.Data.size() == static_cast<std::size_t>(type))
  {
    if (type == mocap::c3d::Int16)
    {
      const std::int16_t v = static_cast<std::int16_t>(value);
      std::memcpy(r.Data.data(), &v, 2);
    }
    else
    {
      const float v = static_cast<float>(value);
      std::memcpy(r.Data.data(), &v, 4);
    }
    return;
  }
  const std::vector<int> dims = r.Count() == 1 ? r.Dimensions : std::vector<int>();
  if (type == mocap::c3d::Int16)
  {
    r.SetInt16({ static_cast<int>(value) });
  }
  else
  {
    r.SetFloat({ static_cast<float>(value) });
  }
  if (r.Count() == 1 && !dims.empty())
  {
    r.Dimensions = dims; // e.g. a [1] array stays [1]
  }
}

// Replace group:name (and name2, name3... beyond 255 entries) unless it already holds `values`.
// `unique`: compare with the labels as the reader makes them unique (analog column names).
void SetStringList(File& file, const char* group, const char* name,
  const std::vector<std::string>& values, bool unique = false)
{
  std::vector<std::string> current = file.ConcatenatedStrings(group, name);
  if (current.size() >= values.size())
  {
    current.resize(values.size());
    if (unique)
    {
      current = mocap::text::UniqueNames(current);
    }
    if (current == values)
    {
      return;
    }
  }
  for (int k = 2; k < 100; ++k)
  {
    file.Remove(group, name + std::to_string(k));
  }
  int width = 1;
  for (const auto& v : values)
  {
    width = std::max(width, static_cast<int>(std::min<std::size_t>(v.size(), 255)));
  }
  if (const Record* old = file.Find(group, name))
  {
    if (old->Type == mocap::c3d::Char && !old->Dimensions.empty())
    {
      width = std::max(width, old->Dimensions[0]);
    }
  }
  std::size_t done = 0;
  int part = 1;
  do
  {
    const std::size_t n = std::min<std::size_t>(255, values.size() - done);
    const std::string partName = part == 1 ? std::string(name) : name + std::to_string(part);
    file.Ensure(group, partName)
      .SetStrings(std::vector<std::string>(values.begin() + done, values.begin() + done + n),
        width);
    done += n;
    ++part;
  } while (done < values.size());
}

void SetTrialField(File& file, const char* name, std::uint64_t value)
{
  file.Ensure("TRIAL", name)
    .SetInt16({ static_cast<int>(static_cast<std::int16_t>(value & 0xffff)),
      static_cast<int>(static_cast<std::int16_t>((value >> 16) & 0xffff)) });
}

std::vector<std::string> StringValues(vtkFieldData* fd, const char* name)
{
  std::vector<std::string> result;
  if (auto* a = vtkStringArray::SafeDownCast(fd->GetAbstractArray(name)))
  {
    for (vtkIdType i = 0; i < a->GetNumberOfValues(); ++i)
    {
      result.push_back(a->GetValue(i));
    }
  }
  return result;
}

// The analog channels to write.
struct AnalogChannels
{
  std::vector<vtkDataArray*> Columns;
  std::vector<std::string> Names;
  std::size_t SamplesPerFrame = 0;
};

// The analog channels of `analog`: every column but a leading Time column, with their samples
// per frame for a take of F frames. An analog table with no rows gives no channels.
bool GatherAnalogChannels(vtkTable* analog, std::size_t F, AnalogChannels& channels,
  std::string& error)
{
  channels = AnalogChannels();
  if (!analog)
  {
    return true;
  }
  for (vtkIdType c = 0; c < analog->GetNumberOfColumns(); ++c)
  {
    const char* name = analog->GetColumnName(c);
    if (c == 0 && name && std::string(name) == "Time")
    {
      continue;
    }
    auto* d = vtkDataArray::SafeDownCast(analog->GetColumn(c));
    if (!d || d->GetNumberOfComponents() != 1)
    {
      error = "analog column " + std::to_string(c) + " is not a one-component numeric array";
      return false;
    }
    channels.Columns.push_back(d);
    channels.Names.push_back(name ? name : "");
  }
  const std::size_t rows = static_cast<std::size_t>(analog->GetNumberOfRows());
  if (channels.Columns.empty() || rows == 0)
  {
    channels = AnalogChannels();
    return true;
  }
  if (F == 0 || rows % F != 0)
  {
    error = "the analog table has " + std::to_string(rows) +
      " rows, not a whole multiple of the take's " + std::to_string(F) + " frames";
    return false;
  }
  channels.SamplesPerFrame = rows / F;
  return true;
}

// POINT:SCALE's magnitude: the source's (residuals are in its units), else one that fits the
// largest coordinate in an int16 file's range, as a float file's readers expect.
double PointScale(const File& file, const double* xyz, const std::uint8_t* valid, std::size_t n)
{
  const double kept = std::fabs(file.Number("POINT", "SCALE", 0.0));
  if (kept > 0 && std::isfinite(kept))
  {
    return kept;
  }
  double maxAbs = 0.0;
  for (std::size_t k = 0; k < n; ++k)
  {
    if (valid[k])
    {
      for (int i = 0; i < 3; ++i)
      {
        if (std::isfinite(xyz[3 * k + i]))
        {
          maxAbs = std::max(maxAbs, std::fabs(xyz[3 * k + i]));
        }
      }
    }
  }
  return maxAbs > 0 ? maxAbs / 32000.0 : 1.0;
}

// The POINT group (and the TRIAL fields) describing the take's points as written.
void DescribePoints(File& file, vtkPolyData* take, const mocap::TakeView& view, double scale,
  std::uint32_t first, std::uint64_t last)
{
  const std::size_t P = static_cast<std::size_t>(view.Joints());
  const std::size_t F = static_cast<std::size_t>(view.Frames());
  const double rate = view.FrameRate();
  SetNumber(file, "POINT", "USED", static_cast<double>(P), mocap::c3d::Int16);
  SetNumber(file, "POINT", "SCALE", -scale, mocap::c3d::Float);
  SetNumber(file, "POINT", "RATE", rate, mocap::c3d::Float);
  SetNumber(file, "POINT", "FRAMES", static_cast<double>(F),
    F <= 32767 ? mocap::c3d::Int16 : mocap::c3d::Float);
  if (F > 65535 || file.Find("POINT", "LONG_FRAMES"))
  {
    // Cortex and QTM store the count again as a float POINT:LONG_FRAMES, which readers prefer
    // to POINT:FRAMES: a stale one would make the written file read back with the old count.
    SetNumber(file, "POINT", "LONG_FRAMES", static_cast<double>(F), mocap::c3d::Float);
  }
  SetStringList(file, "POINT", "LABELS", view.JointNames());
  {
    const std::string units = vtkMocapTake::GetUnits(take);
    if (file.ConcatenatedStrings("POINT", "UNITS") != std::vector<std::string>{ units })
    {
      file.Ensure("POINT", "UNITS").SetString(units);
    }
  }
  {
    // The take's up axis as POINT:Y_SCREEN ("+Y", "-Z", ...), which the reader turns back into
    // UpAxis. A file without it reads as Z up, so it is added only for another axis.
    const std::string up = vtkMocapTake::GetUpAxis(take);
    const std::string screen = up.empty() || up[0] == '+' || up[0] == '-' ? up : "+" + up;
    const bool present = file.Find("POINT", "Y_SCREEN") != nullptr;
    if (screen.size() == 2 && (present ? file.ConcatenatedStrings("POINT", "Y_SCREEN") !=
                                  std::vector<std::string>{ screen }
                                       : screen != "+Z"))
    {
      file.Ensure("POINT", "Y_SCREEN").SetString(screen);
      if (!file.Find("POINT", "X_SCREEN"))
      {
        file.Ensure("POINT", "X_SCREEN").SetString(screen[1] == 'X' ? "+Y" : "+X");
      }
    }
  }
  if (F > 65535 || last > 65535 || file.Find("TRIAL", "ACTUAL_START_FIELD") ||
    file.Find("TRIAL", "ACTUAL_END_FIELD"))
  {
    SetTrialField(file, "ACTUAL_START_FIELD", first);
    SetTrialField(file, "ACTUAL_END_FIELD", F > 0 ? last : first);
  }
}

// The ANALOG group describing the channels as written (`S` samples per frame at `rate`).
void DescribeAnalog(File& file, vtkTable* analog, const AnalogChannels& channels, double rate)
{
  const std::size_t C = channels.Columns.size();
  const std::size_t S = channels.SamplesPerFrame;
  const std::vector<std::string>& channelNames = channels.Names;
  // The source's scaling is kept when the channels are the same ones.
  const bool sameChannels = C > 0 &&
    static_cast<std::size_t>(std::max(0.0, file.Number("ANALOG", "USED", 0.0))) == C &&
    file.Find("ANALOG", "SCALE") && file.Find("ANALOG", "SCALE")->Count() >= C &&
    file.Find("ANALOG", "OFFSET") && file.Find("ANALOG", "OFFSET")->Count() >= C;
  SetNumber(file, "ANALOG", "USED", static_cast<double>(C), mocap::c3d::Int16);
  if (C > 0)
  {
    SetNumber(file, "ANALOG", "RATE", static_cast<double>(S) * rate, mocap::c3d::Float);
    SetStringList(file, "ANALOG", "LABELS", channelNames, true);
    if (!sameChannels)
    {
      SetNumber(file, "ANALOG", "GEN_SCALE", 1.0, mocap::c3d::Float);
      file.Ensure("ANALOG", "SCALE").SetFloat(std::vector<float>(C, 1.0f));
      file.Ensure("ANALOG", "OFFSET").SetInt16(std::vector<int>(C, 0));
      if (C == 1)
      {
        file.Find("ANALOG", "SCALE")->Dimensions = { 1 };
        file.Find("ANALOG", "OFFSET")->Dimensions = { 1 };
      }
      const auto units = StringValues(analog->GetFieldData(), "Units");
      if (units.size() == C)
      {
        SetStringList(file, "ANALOG", "UNITS", units);
      }
    }
  }
}

// Events of a take that did not come from a C3D file go into an EVENT group.
void AddEventGroup(File& file, vtkFieldData* fd)
{
  const auto eventLabels = StringValues(fd, "EventLabels");
  auto* eventTimes = vtkDataArray::SafeDownCast(fd->GetAbstractArray("EventTimes"));
  if (eventTimes && file.Head.EventCount == 0 && !file.Find("EVENT", "TIMES") &&
    eventTimes->GetNumberOfTuples() > 0 && eventTimes->GetNumberOfTuples() <= 255)
  {
    const vtkIdType n = eventTimes->GetNumberOfTuples();
    std::vector<float> times;
    std::vector<std::string> labels = eventLabels, contexts = StringValues(fd, "EventContexts");
    labels.resize(n);
    contexts.resize(n);
    for (vtkIdType i = 0; i < n; ++i)
    {
      times.push_back(0.0f);
      times.push_back(static_cast<float>(eventTimes->GetTuple1(i)));
    }
    SetNumber(file, "EVENT", "USED", static_cast<double>(n), mocap::c3d::Int16);
    Record& t = file.Ensure("EVENT", "TIMES");
    t.SetFloat(times);
    t.Dimensions = { 2, static_cast<int>(n) };
    SetStringList(file, "EVENT", "LABELS", labels);
    SetStringList(file, "EVENT", "CONTEXTS", contexts);
  }
}
} // namespace

vtkMocapC3DWriter::vtkMocapC3DWriter()
{
  this->SetNumberOfInputPorts(2);
}

void vtkMocapC3DWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
}

void vtkMocapC3DWriter::SetAnalogData(vtkTable* table)
{
  this->SetInputDataObject(1, table);
}

void vtkMocapC3DWriter::SetAnalogConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(1, output);
}

int vtkMocapC3DWriter::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkTable");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
    return 1;
  }
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

void vtkMocapC3DWriter::WriteData()
{
  this->SetErrorCode(vtkErrorCode::NoError);
  auto* take = vtkPolyData::SafeDownCast(this->GetInputDataObject(0, 0));
  vtkTable* analog = this->GetNumberOfInputConnections(1) > 0
    ? vtkTable::SafeDownCast(this->GetInputDataObject(1, 0))
    : nullptr;
  std::string error;
  if (!this->WriteFile(take, analog, error))
  {
    vtkErrorMacro(<< this->FileName << ": " << error);
    if (this->GetErrorCode() == vtkErrorCode::NoError)
    {
      this->SetErrorCode(vtkErrorCode::UnknownError);
    }
  }
}

bool vtkMocapC3DWriter::WriteFile(vtkPolyData* take, vtkTable* analog, std::string& error)
{
  if (this->FileName.empty())
  {
    this->SetErrorCode(vtkErrorCode::NoFileNameError);
    error = "no FileName set";
    return false;
  }
  mocap::TakeView view;
  std::string viewError;
  if (!take || !view.Bind(take, viewError))
  {
    error = "the input is not a take: " + (take ? viewError : std::string("no input"));
    return false;
  }
  const std::size_t P = static_cast<std::size_t>(view.Joints());
  const std::size_t F = static_cast<std::size_t>(view.Frames());
  const double rate = view.FrameRate();
  if (!(rate > 0) || !std::isfinite(rate))
  {
    error = "the take's frame rate " + std::to_string(rate) + " is not a positive number";
    return false;
  }
  if (P > 65535)
  {
    error = std::to_string(P) + " markers: C3D holds at most 65535";
    return false;
  }
  auto* pointArray = take->GetPoints() ? take->GetPoints()->GetData() : nullptr;
  if (!pointArray || pointArray->GetDataType() != VTK_DOUBLE)
  {
    error = "the take's points are not double precision";
    return false;
  }
  const double* xyz = static_cast<const double*>(pointArray->GetVoidPointer(0));
  const std::uint8_t* valid = view.Valid();
  vtkDataArray* residual = take->GetPointData()->GetArray(mocap::arrays::Residual);
  if (residual && (residual->GetNumberOfTuples() != take->GetNumberOfPoints() ||
                    residual->GetNumberOfComponents() != 1))
  {
    residual = nullptr;
  }

  vtkFieldData* fd = take->GetFieldData();
  File file;
  if (!mocap::c3d::LoadParameters(fd, file, error))
  {
    return false;
  }

  AnalogChannels channels;
  if (!GatherAnalogChannels(analog, F, channels, error))
  {
    return false;
  }
  const std::vector<vtkDataArray*>& columns = channels.Columns;
  const std::size_t S = channels.SamplesPerFrame;
  const std::size_t C = columns.size();
  if (C * S > 65535)
  {
    error = std::to_string(C) + " analog channels x " + std::to_string(S) +
      " samples per frame do not fit the header's 16-bit count";
    return false;
  }

  const double scale = PointScale(file, xyz, valid, F * P);
  const std::uint32_t first = static_cast<std::uint32_t>(
    std::max<long long>(1, std::llround(view.StartTime() * rate) + 1));
  const std::uint64_t last = static_cast<std::uint64_t>(first) + F - 1;

  DescribePoints(file, take, view, scale, first, last);
  DescribeAnalog(file, analog, channels, rate);
  AddEventGroup(file, fd);

  mocap::c3d::Header& h = file.Head;
  h.PointCount = static_cast<std::uint16_t>(P);
  h.AnalogPerFrame = static_cast<std::uint16_t>(C * S);
  h.FirstFrame = static_cast<std::uint16_t>(std::min<std::uint64_t>(first, 65535));
  h.LastFrame = static_cast<std::uint16_t>(
    F == 0 ? h.FirstFrame - 1 : std::min<std::uint64_t>(last, 65535));
  h.Scale = static_cast<float>(-scale);
  h.AnalogSamplesPerFrame = static_cast<std::uint16_t>(S);
  h.FrameRate = static_cast<float>(rate);

  std::vector<std::uint8_t> head;
  if (!mocap::c3d::SerializeHeaderAndParameters(file, head, error))
  {
    this->SetErrorCode(vtkErrorCode::FileFormatError);
    return false;
  }
  // Read our own parameters back the way a reader will, to scale analog values consistently.
  mocap::c3d::Layout layout;
  std::vector<std::string> ignored;
  if (!mocap::c3d::ComputeLayout(file, std::uint64_t(1) << 62, layout, error, ignored) ||
    layout.Points != P || layout.AnalogChannels != C || layout.AnalogSamplesPerFrame != S ||
    !layout.IsFloat)
  {
    error = "internal error: the parameters written do not describe the data (" + error + ")";
    return false;
  }

  // Plain arrays for the encoder: the take's own where they are doubles, else a copy.
  std::vector<std::vector<double>> copies;
  auto asDoubles = [&copies](vtkDataArray* array) -> const double* {
    if (array->GetDataType() == VTK_DOUBLE && array->HasStandardMemoryLayout())
    {
      return static_cast<const double*>(array->GetVoidPointer(0));
    }
    copies.emplace_back(static_cast<std::size_t>(array->GetNumberOfTuples()));
    for (vtkIdType i = 0; i < array->GetNumberOfTuples(); ++i)
    {
      copies.back()[static_cast<std::size_t>(i)] = array->GetTuple1(i);
    }
    return copies.back().data();
  };
  mocap::c3d::EncodeSource source;
  source.Points = xyz;
  source.Valid = valid;
  source.Frames = F;
  source.Residuals = residual ? asDoubles(residual) : nullptr;
  for (vtkDataArray* column : columns)
  {
    source.Analog.push_back(asDoubles(column));
  }

  mocap::AtomicFile out;
  if (!out.Open(this->FileName, error))
  {
    this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
    return false;
  }
  auto sink = [&out](const std::uint8_t* bytes, std::size_t size, std::string& why) {
    return out.Write(bytes, size, why);
  };
  if (!out.Write(head.data(), head.size(), error) ||
    !mocap::c3d::EncodeFloatData(layout, scale, source, head.size(), sink,
      [this](double fraction) { this->UpdateProgress(fraction); }, error))
  {
    this->SetErrorCode(vtkErrorCode::OutOfDiskSpaceError);
    return false;
  }
  if (!out.Commit(error))
  {
    this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
    return false;
  }
  return true;
}
