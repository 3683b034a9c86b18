#include "vtkMocapC3DReader.h"

#include "MocapC3DFieldData.h"
#include "MocapC3DFile.h"
#include "MocapTakeArrays.h"
#include "MocapTextLines.h"
#include "vtkMocapTake.h"

#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkErrorCode.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <filesystem>
#include <fstream>
#include <system_error>

namespace fs = std::filesystem;

vtkStandardNewMacro(vtkMocapC3DReader);

vtkMocapC3DReader::vtkMocapC3DReader()
{
  this->SetNumberOfOutputPorts(2);
}

void vtkMocapC3DReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ReadAnalog: " << (this->ReadAnalog ? "on" : "off") << "\n";
}

vtkTable* vtkMocapC3DReader::GetAnalogOutput()
{
  return vtkTable::SafeDownCast(this->GetOutputDataObject(1));
}

int vtkMocapC3DReader::FillOutputPortInformation(int port, vtkInformation* info)
{
  if (port == 1)
  {
    info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkTable");
    return 1;
  }
  return this->Superclass::FillOutputPortInformation(port, info);
}

bool vtkMocapC3DReader::CanReadFile(const char* path)
{
  std::error_code ec;
  if (!path || !fs::is_regular_file(path, ec))
  {
    return false;
  }
  std::ifstream in(path, std::ios::binary);
  std::vector<std::uint8_t> head(mocap::c3d::BlockSize);
  if (!in.read(reinterpret_cast<char*>(head.data()), head.size()) || head[1] != 0x50 ||
    head[0] == 0)
  {
    return false;
  }
  in.seekg(static_cast<std::streamoff>((head[0] - 1) * mocap::c3d::BlockSize + 3));
  char proc = 0;
  return in.get(proc) && proc >= 84 && proc <= 86;
}

namespace
{
std::string UpAxisFromScreen(const mocap::c3d::File& model)
{
  const mocap::c3d::Record* r = model.Find("POINT", "Y_SCREEN");
  if (r && r->Type == mocap::c3d::Char)
  {
    std::string s;
    for (const auto& part : r->Strings())
    {
      s += part;
    }
    if (s.size() == 2 && (s[0] == '+' || s[0] == '-'))
    {
      const char axis = static_cast<char>(s[1] & ~0x20);
      if (axis == 'X' || axis == 'Y' || axis == 'Z')
      {
        return s[0] == '+' ? std::string(1, axis) : std::string("-") + axis;
      }
    }
  }
  return "Z";
}

std::string JoinedString(const mocap::c3d::File& model, const char* group, const char* name)
{
  std::string s;
  const mocap::c3d::Record* r = model.Find(group, name);
  if (r && r->Type == mocap::c3d::Char)
  {
    for (const auto& part : r->Strings())
    {
      s += part;
    }
  }
  return s;
}

// Header, parameters and layout of `file` (of `size` bytes), from its first blocks.
bool ParseModel(const std::string& file, std::uint64_t size, mocap::c3d::File& model,
  mocap::c3d::Layout& shape, std::string& error, std::vector<std::string>& warnings,
  unsigned long& code)
{
  std::ifstream stream(file, std::ios::binary);
  if (!stream)
  {
    error = "cannot open the file for reading";
    code = vtkErrorCode::CannotOpenFileError;
    return false;
  }
  std::vector<std::uint8_t> prefix(
    static_cast<std::size_t>(std::min<std::uint64_t>(size, mocap::c3d::MaxPrefixBytes)));
  if (!prefix.empty() && !stream.read(reinterpret_cast<char*>(prefix.data()), prefix.size()))
  {
    error = "cannot read the first " + std::to_string(prefix.size()) + " bytes";
    code = vtkErrorCode::PrematureEndOfFileError;
    return false;
  }
  code = vtkErrorCode::FileFormatError;
  return mocap::c3d::ParseHeaderAndParameters(prefix.data(), prefix.size(), model, error,
           warnings) &&
    mocap::c3d::ComputeLayout(model, size, shape, error, warnings);
}

} // namespace

bool vtkMocapC3DReader::ReadInformation(const std::string& file, TakeInformation& information)
{
  std::error_code ec;
  const std::uint64_t size = fs::file_size(file, ec);
  mocap::c3d::File model;
  mocap::c3d::Layout shape;
  std::string error;
  std::vector<std::string> warnings; // reported once, by ReadData
  unsigned long code = vtkErrorCode::NoError;
  if (!ParseModel(file, size, model, shape, error, warnings, code))
  {
    return this->Fail(code, error);
  }
  information.Frames = static_cast<vtkIdType>(shape.Frames);
  information.Joints = static_cast<int>(shape.Points);
  information.FrameRate = shape.PointRate;
  information.StartTime = (static_cast<double>(shape.FirstFrame) - 1.0) / shape.PointRate;
  return true;
}

bool vtkMocapC3DReader::ReadData(
  const std::string& file, vtkPolyData* take, const std::vector<vtkDataObject*>& outputs)
{
  vtkTable* table = outputs.size() > 1 ? vtkTable::SafeDownCast(outputs[1]) : nullptr;
  if (!table)
  {
    return this->Fail(vtkErrorCode::UnknownError, "output port 1 is not a vtkTable");
  }
  std::error_code ec;
  const std::uint64_t size = fs::file_size(file, ec);
  mocap::c3d::File model;
  mocap::c3d::Layout shape;
  std::string error;
  std::vector<std::string> warnings;
  unsigned long code = vtkErrorCode::NoError;
  if (!ParseModel(file, size, model, shape, error, warnings, code))
  {
    return this->Fail(code, error);
  }
  const std::size_t F = shape.Frames;
  const std::size_t P = shape.Points;
  const vtkIdType samples = static_cast<vtkIdType>(F * P);
  const bool analog = this->ReadAnalog && shape.AnalogChannels > 0;
  const std::size_t C = analog ? shape.AnalogChannels : 0;
  const std::size_t S = shape.AnalogSamplesPerFrame;

  const auto labels = mocap::c3d::PointLabels(model, P, warnings);
  // Unique among themselves and against the table's Time column.
  std::vector<std::string> analogLabels = mocap::c3d::AnalogLabels(model, C, warnings);
  analogLabels.insert(analogLabels.begin(), "Time");
  analogLabels = mocap::text::UniqueNames(analogLabels);
  analogLabels.erase(analogLabels.begin());

  // Allocate the take's arrays once; the decoder writes straight into them.
  vtkMocapTake::Initialize(take, 0, static_cast<int>(P), false);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(samples);
  vtkNew<vtkUnsignedCharArray> valid;
  valid->SetName(mocap::arrays::Valid);
  valid->SetNumberOfValues(samples);
  vtkNew<vtkDoubleArray> residual;
  residual->SetName(mocap::arrays::Residual);
  residual->SetNumberOfValues(samples);
  mocap::c3d::Destination out;
  out.Points = static_cast<double*>(points->GetVoidPointer(0));
  out.Valid = valid->GetPointer(0);
  out.Residuals = residual->GetPointer(0);
  std::vector<vtkSmartPointer<vtkDoubleArray>> columns;
  for (std::size_t c = 0; c < C; ++c)
  {
    auto column = vtkSmartPointer<vtkDoubleArray>::New();
    column->SetNumberOfValues(static_cast<vtkIdType>(F * S));
    out.Analog.push_back(column->GetPointer(0));
    columns.push_back(column);
  }

  std::size_t nonFinite = 0;
  if (F > 0)
  {
    std::ifstream stream(file, std::ios::binary);
    stream.seekg(static_cast<std::streamoff>(shape.DataOffset));
    const std::size_t chunkFrames =
      std::max<std::size_t>(1, std::min<std::size_t>(F, (4u << 20) / shape.FrameBytes));
    std::vector<std::uint8_t> buffer(chunkFrames * shape.FrameBytes);
    for (std::size_t f = 0; f < F; f += chunkFrames)
    {
      const std::size_t n = std::min(chunkFrames, F - f);
      if (!stream.read(reinterpret_cast<char*>(buffer.data()),
            static_cast<std::streamsize>(n * shape.FrameBytes)))
      {
        return this->Fail(vtkErrorCode::PrematureEndOfFileError,
          "cannot read frame " + std::to_string(f) + " at byte " +
            std::to_string(shape.DataOffset + f * shape.FrameBytes) + " (file changed?)");
      }
      nonFinite += mocap::c3d::DecodeFrames(model, shape, buffer.data(), n, f, out);
      this->UpdateProgress(static_cast<double>(f + n) / static_cast<double>(F));
    }
  }
  if (nonFinite > 0)
  {
    warnings.push_back(std::to_string(nonFinite) +
      " samples have a valid residual but non-finite coordinates: stored as missing");
  }
  // No capture volume is a hundred kilometres wide (1e8 mm; 1e8 m is absurder still): such
  // values come from a misread data section (a wrong DATA_START or SCALE), so say so.
  {
    const double* xyz = out.Points;
    std::size_t far = 0;
    double largest = 0.0;
    for (std::size_t i = 0; i < 3 * F * P; ++i)
    {
      const double a = std::fabs(xyz[i]);
      if (a > 1e8) // NaN (missing) compares false
      {
        ++far;
        largest = std::max(largest, a);
      }
    }
    if (far > 0)
    {
      std::ostringstream text;
      text << far << " coordinates are beyond 1e8 " << JoinedString(model, "POINT", "UNITS")
           << " (the largest " << largest << "): the data section is probably misread (check "
           << "POINT:DATA_START and POINT:SCALE)";
      warnings.push_back(text.str());
    }
  }
  for (const auto& w : warnings)
  {
    this->Warn(w);
  }

  take->SetPoints(points);
  take->GetPointData()->AddArray(valid);
  take->GetPointData()->AddArray(residual);
  for (std::size_t j = 0; j < P; ++j)
  {
    vtkMocapTake::SetJoint(take, static_cast<int>(j), labels[j], -1);
  }
  vtkMocapTake::SetFrameRate(take, shape.PointRate);
  vtkMocapTake::SetStartTime(take, (static_cast<double>(shape.FirstFrame) - 1.0) / shape.PointRate);
  vtkMocapTake::SetUnits(take, JoinedString(model, "POINT", "UNITS"));
  vtkMocapTake::SetUpAxis(take, UpAxisFromScreen(model));
  vtkMocapTake::SetSource(take, "C3D", file);
  if (P == 0)
  {
    // An analog-only file: the take has no markers, and its frames are the analog data's
    // (FrameTimes gives a take with no joints its frame count).
    std::vector<double> frameTimes(F);
    const double start = (static_cast<double>(shape.FirstFrame) - 1.0) / shape.PointRate;
    for (std::size_t f = 0; f < F; ++f)
    {
      frameTimes[f] = start + static_cast<double>(f) / shape.PointRate;
    }
    vtkMocapTake::SetFieldValues(take->GetFieldData(), "FrameTimes", frameTimes);
  }

  vtkFieldData* fd = take->GetFieldData();
  mocap::c3d::StoreParameters(model, fd);
  vtkMocapTake::SetFieldString(fd, mocap::c3d::ProcessorArray,
    model.Proc == mocap::c3d::Processor::DEC
      ? "DEC"
      : (model.Proc == mocap::c3d::Processor::MIPS ? "MIPS" : "Intel"));
  vtkMocapTake::SetFieldString(
    fd, mocap::c3d::DataFormatArray, shape.IsFloat ? "float" : "integer");
  vtkNew<vtkIntArray> channelCount;
  channelCount->SetName("AnalogChannels");
  channelCount->InsertNextValue(static_cast<int>(shape.AnalogChannels));
  fd->AddArray(channelCount);
  vtkMocapTake::SetFieldDouble(fd, "AnalogRate", static_cast<double>(S) * shape.PointRate);

  const auto events = mocap::c3d::Events(model);
  if (!events.empty())
  {
    std::vector<std::string> eventLabels, contexts, descriptions;
    std::vector<double> times;
    for (const auto& e : events)
    {
      eventLabels.push_back(e.Label);
      contexts.push_back(e.Context);
      descriptions.push_back(e.Description);
      times.push_back(e.Time);
    }
    vtkMocapTake::SetFieldStrings(fd, "EventLabels", eventLabels);
    vtkMocapTake::SetFieldValues(fd, "EventTimes", times);
    vtkMocapTake::SetFieldStrings(fd, "EventContexts", contexts);
    vtkMocapTake::SetFieldStrings(fd, "EventDescriptions", descriptions);
  }

  // Port 1: the analog table, time first.
  if (analog)
  {
    const double start = (static_cast<double>(shape.FirstFrame) - 1.0) / shape.PointRate;
    const double rate = static_cast<double>(S) * shape.PointRate;
    vtkNew<vtkDoubleArray> time;
    time->SetName("Time");
    time->SetNumberOfValues(static_cast<vtkIdType>(F * S));
    for (vtkIdType i = 0; i < time->GetNumberOfValues(); ++i)
    {
      time->SetValue(i, start + static_cast<double>(i) / rate);
    }
    // Room for every column at once: vtkFieldData grows its list by one array per AddArray
    // otherwise, a copy of the whole list each time: quadratic in the channels (65535, a
    // hostile ANALOG:USED, took 96 s of CPU in the AddressSanitizer build; 1 s with this).
    table->GetRowData()->AllocateArrays(static_cast<int>(C + 1));
    table->AddColumn(time);
    // Added without a name, then named: vtkFieldData::AddArray looks for an array of the same
    // name first, which made 65535 channels (a hostile ANALOG:USED) quadratic. The labels are
    // unique already (mocap::text::UniqueNames).
    for (std::size_t c = 0; c < C; ++c)
    {
      table->AddColumn(columns[c]);
      columns[c]->SetName(analogLabels[c].c_str());
    }
    auto units = model.ConcatenatedStrings("ANALOG", "UNITS");
    auto descriptions = model.ConcatenatedStrings("ANALOG", "DESCRIPTIONS");
    units.resize(C);
    descriptions.resize(C);
    vtkMocapTake::SetFieldStrings(table->GetFieldData(), "Units", units);
    vtkMocapTake::SetFieldStrings(table->GetFieldData(), "Descriptions", descriptions);
  }
  return true;
}

std::string vtkMocapC3DReader::GetSettingsKey()
{
  return this->Superclass::GetSettingsKey() +
    "|ReadAnalog=" + std::string(this->ReadAnalog ? "1" : "0");
}
