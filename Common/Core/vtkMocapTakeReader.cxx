#include "vtkMocapTakeReader.h"

#include "MocapFileStamp.h"
#include "MocapMappedFile.h"
#include "MocapParallel.h"
#include "MocapTextLines.h"
#include "vtkMocapTake.h"

#include "vtkDataObject.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <new>

#include <sys/stat.h>

struct vtkMocapTakeReader::Cache
{
  mocap::FileStamp Stamp;       // of the file read
  std::string Settings;         // GetSettingsKey() when it was read
  bool HasInformation = false;  // Information is the file's
  TakeInformation Information;
  std::vector<vtkSmartPointer<vtkDataObject>> Outputs; // empty until ReadData succeeded

  bool Matches(const mocap::FileStamp& stamp, const std::string& settings) const
  {
    return this->Stamp.Matches(stamp) && this->Settings == settings;
  }
};

vtkMocapTakeReader::vtkMocapTakeReader()
  : Cached(new Cache)
{
  this->SetNumberOfInputPorts(0);
}

vtkMocapTakeReader::~vtkMocapTakeReader()
{
  this->SetFileName(nullptr);
  this->SetOutputUnits(nullptr);
}

void vtkMocapTakeReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "OutputUnits: " << (this->OutputUnits ? this->OutputUnits : "") << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
}

const char* vtkMocapTakeReader::GetErrorCodeName(unsigned long code)
{
  switch (code)
  {
    case OutOfMemoryError:
      return "OutOfMemoryError";
    case UnitsError:
      return "UnitsError";
    default:
      return vtkErrorCode::GetStringFromErrorCode(code);
  }
}

bool vtkMocapTakeReader::Fail(unsigned long code, const std::string& problem)
{
  const std::string file = this->FileName ? this->FileName : "";
  this->LastError = mocap::text::Printable(file.empty() ? problem : file + ": " + problem);
  vtkErrorMacro(<< this->LastError);
  this->SetErrorCode(code);
  return false;
}

void vtkMocapTakeReader::Warn(const std::string& problem)
{
  const std::string file = this->FileName ? this->FileName : "";
  vtkWarningMacro(<< mocap::text::Printable(file + ": " + problem));
}

std::function<void(double)> vtkMocapTakeReader::ProgressRange(double from, double to)
{
  return [this, from, to](double p) { this->UpdateProgress(from + (to - from) * p); };
}

bool vtkMocapTakeReader::ReadPrefix(
  const std::string& fileName, std::size_t maxBytes, std::string& bytes, bool& wholeFile)
{
  bytes.clear();
  wholeFile = false;
  std::ifstream in(fileName, std::ios::binary);
  if (!in)
  {
    return this->Fail(vtkErrorCode::CannotOpenFileError,
      std::string("cannot be opened: ") + std::strerror(errno));
  }
  // No more than the file holds (and one byte to see that it ended): a small file's read
  // does not zero-fill the whole `maxBytes` first.
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(fileName, ec);
  if (!ec && size < maxBytes)
  {
    maxBytes = static_cast<std::size_t>(size) + 1;
  }
  bytes.resize(maxBytes);
  in.read(&bytes[0], static_cast<std::streamsize>(maxBytes));
  bytes.resize(static_cast<std::size_t>(in.gcount()));
  wholeFile = bytes.size() < maxBytes || in.peek() == std::char_traits<char>::eof();
  if (!wholeFile)
  {
    const std::size_t end = bytes.find_last_of("\r\n");
    bytes.resize(end == std::string::npos ? 0 : end + 1);
  }
  return true;
}

bool vtkMocapTakeReader::ParseMappedFile(const std::string& fileName, const ParseFunction& parse)
{
  std::string error;
  mocap::MappedFile file;
  if (!file.Open(fileName, error))
  {
    return this->Fail(vtkErrorCode::CannotOpenFileError, error);
  }
  std::vector<std::string> warnings;
  const bool parsed =
    parse(file.Data(), file.Size(), error, warnings, this->ProgressRange(0.0, 0.9));
  for (const auto& w : warnings)
  {
    this->Warn(w);
  }
  return parsed || this->Fail(vtkErrorCode::FileFormatError, error);
}

std::string vtkMocapTakeReader::GetSettingsKey()
{
  return std::string("OutputUnits=") + (this->OutputUnits ? this->OutputUnits : "");
}

int vtkMocapTakeReader::GetEffectiveThreads() const
{
  return this->NumberOfThreads > 0 ? this->NumberOfThreads : mocap::DefaultThreads();
}

bool vtkMocapTakeReader::CheckFile(const std::string& fileName)
{
  if (fileName.empty())
  {
    return this->Fail(vtkErrorCode::NoFileNameError, "no FileName was set");
  }
  if (this->OutputUnits && *this->OutputUnits &&
    vtkMocapTake::MillimetresPerUnit(this->OutputUnits) == 0.0)
  {
    return this->Fail(UnitsError,
      std::string("unknown OutputUnits '") + this->OutputUnits + "' (known: mm, cm, m, in, ft)");
  }
  // stat, not open: opening a named pipe would block until a writer comes.
  struct stat info;
  if (::stat(fileName.c_str(), &info) != 0)
  {
    return errno == ENOENT
      ? this->Fail(vtkErrorCode::FileNotFoundError, "no such file")
      : this->Fail(vtkErrorCode::CannotOpenFileError,
          std::string("cannot be read: ") + std::strerror(errno));
  }
  if (S_ISDIR(info.st_mode))
  {
    return this->Fail(vtkErrorCode::CannotOpenFileError, "is a directory, not a file");
  }
  if (!S_ISREG(info.st_mode))
  {
    return this->Fail(vtkErrorCode::CannotOpenFileError,
      "is not a regular file (a named pipe, socket or device): refused");
  }
  if (info.st_size == 0)
  {
    return this->Fail(vtkErrorCode::PrematureEndOfFileError, "is empty");
  }
  return true;
}

void vtkMocapTakeReader::ClearOutputs(vtkInformationVector* outputVector)
{
  for (int port = 0; outputVector && port < outputVector->GetNumberOfInformationObjects(); ++port)
  {
    vtkInformation* info = outputVector->GetInformationObject(port);
    if (vtkDataObject* output = info ? info->Get(vtkDataObject::DATA_OBJECT()) : nullptr)
    {
      output->Initialize();
    }
  }
}

bool vtkMocapTakeReader::ConvertUnits(vtkPolyData* take)
{
  if (!this->OutputUnits || !*this->OutputUnits)
  {
    return true;
  }
  const std::string from = vtkMocapTake::GetUnits(take);
  if (from == this->OutputUnits)
  {
    return true;
  }
  if (!vtkMocapTake::ConvertLengthUnits(take, this->OutputUnits))
  {
    return this->Fail(UnitsError,
      "cannot convert lengths from '" + from + "' to '" + this->OutputUnits +
        "' (known units: mm, cm, m, in, ft)");
  }
  return true;
}

bool vtkMocapTakeReader::ReadAll(const std::string& fileName)
{
  Cache& cache = *this->Cached;
  cache.Outputs.clear();
  std::vector<vtkSmartPointer<vtkDataObject>> outputs;
  std::vector<vtkDataObject*> raw;
  const int ports = this->GetNumberOfOutputPorts();
  for (int port = 0; port < ports; ++port)
  {
    vtkInformation* info = this->CurrentOutputs
      ? this->CurrentOutputs->GetInformationObject(port)
      : nullptr;
    vtkDataObject* prototype = info ? info->Get(vtkDataObject::DATA_OBJECT()) : nullptr;
    vtkSmartPointer<vtkDataObject> object;
    if (prototype)
    {
      object.TakeReference(prototype->NewInstance());
    }
    else if (port == 0)
    {
      object = vtkSmartPointer<vtkPolyData>::New();
    }
    outputs.push_back(object);
    raw.push_back(object);
  }
  auto* take = vtkPolyData::SafeDownCast(raw.empty() ? nullptr : raw[0]);
  if (!take)
  {
    return this->Fail(vtkErrorCode::UnknownError, "output port 0 is not a vtkPolyData");
  }
  try
  {
    if (!this->ReadData(fileName, take, raw) || !this->ConvertUnits(take))
    {
      return false;
    }
  }
  catch (const std::bad_alloc&)
  {
    return this->Fail(OutOfMemoryError, "not enough memory to read the take");
  }
  cache.Outputs = std::move(outputs);
  cache.Information.Frames = vtkMocapTake::GetNumberOfFrames(take);
  cache.Information.Joints = vtkMocapTake::GetNumberOfJoints(take);
  cache.Information.FrameRate = vtkMocapTake::GetFrameRate(take);
  cache.Information.StartTime = vtkMocapTake::GetStartTime(take);
  cache.HasInformation = true;
  return true;
}

bool vtkMocapTakeReader::ReadInformation(const std::string& fileName, TakeInformation& information)
{
  if (!this->ReadAll(fileName))
  {
    return false;
  }
  information = this->Cached->Information;
  return true;
}

bool vtkMocapTakeReader::Read(const std::string& fileName, const mocap::FileStamp& stamp,
  vtkInformationVector* outputVector, bool wholeTake)
{
  Cache& cache = *this->Cached;
  this->CurrentOutputs = outputVector;
  bool ok = false;
  try
  {
    TakeInformation information;
    ok = wholeTake ? this->ReadAll(fileName) : this->ReadInformation(fileName, information);
    if (ok && !wholeTake)
    {
      cache.Information = information;
      cache.HasInformation = true;
    }
  }
  catch (const std::bad_alloc&)
  {
    ok = this->Fail(OutOfMemoryError, "not enough memory to read the take");
  }
  this->CurrentOutputs = nullptr;
  if (!ok)
  {
    *this->Cached = Cache();
    this->ClearOutputs(outputVector);
    return false;
  }
  cache.Stamp = stamp;
  cache.Settings = this->GetSettingsKey();
  return true;
}

int vtkMocapTakeReader::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  this->SetErrorCode(vtkErrorCode::NoError);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkMocapTake::RemoveTakeInformation(outInfo);
  const std::string fileName = this->FileName ? this->FileName : "";
  Cache& cache = *this->Cached;
  if (!this->CheckFile(fileName))
  {
    *this->Cached = Cache();
    this->ClearOutputs(outputVector);
    return 0;
  }
  const mocap::FileStamp stamp(fileName);
  if (!cache.HasInformation || !cache.Matches(stamp, this->GetSettingsKey()))
  {
    *this->Cached = Cache();
    if (!this->Read(fileName, stamp, outputVector, false))
    {
      return 0;
    }
  }
  const TakeInformation& i = cache.Information;
  vtkMocapTake::SetTakeInformation(outInfo, i.Frames, i.Joints, i.FrameRate, i.StartTime);
  return 1;
}

int vtkMocapTakeReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  this->ClearOutputs(outputVector);
  this->SetErrorCode(vtkErrorCode::NoError);
  const std::string fileName = this->FileName ? this->FileName : "";
  Cache& cache = *this->Cached;
  if (!this->CheckFile(fileName))
  {
    *this->Cached = Cache();
    return 0;
  }
  const mocap::FileStamp stamp(fileName);
  const bool fresh = cache.Matches(stamp, this->GetSettingsKey());
  if (!fresh || cache.Outputs.empty())
  {
    this->UpdateProgress(0.0);
    if (!this->Read(fileName, stamp, outputVector, true))
    {
      return 0;
    }
  }
  // What the header claimed may differ from what was read (a count that disagrees with the
  // rows): the keys now say what the take holds.
  const TakeInformation& i = cache.Information;
  vtkMocapTake::SetTakeInformation(
    outputVector->GetInformationObject(0), i.Frames, i.Joints, i.FrameRate, i.StartTime);
  for (int port = 0; port < outputVector->GetNumberOfInformationObjects(); ++port)
  {
    vtkInformation* info = outputVector->GetInformationObject(port);
    vtkDataObject* output = info ? info->Get(vtkDataObject::DATA_OBJECT()) : nullptr;
    if (output && port < static_cast<int>(cache.Outputs.size()) && cache.Outputs[port])
    {
      output->ShallowCopy(cache.Outputs[port]);
    }
  }
  this->UpdateProgress(1.0);
  return 1;
}
