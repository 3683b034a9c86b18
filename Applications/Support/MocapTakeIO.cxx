#include "MocapTakeIO.h"

#include "MocapApplication.h"
#include "vtkMocapBVHReader.h"
#include "vtkMocapBVHWriter.h"
#include "vtkMocapC3DReader.h"
#include "vtkMocapC3DWriter.h"
#include "vtkMocapCSVWriter.h"
#include "vtkMocapOpenSimSTOReader.h"
#include "vtkMocapSensorTableReader.h"
#include "vtkMocapTRCReader.h"
#include "vtkMocapTRCWriter.h"
#include "vtkMocapHDF5Reader.h"
#include "vtkMocapHDF5Writer.h"
#include "vtkMocapTake.h"

#include "vtkAlgorithm.h"
#include "vtkErrorCode.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkWriter.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace mocap
{
namespace app
{
namespace
{
// One reader per readable extension; `format` gets the format's short name.
vtkSmartPointer<vtkAlgorithm> MakeReader(
  const std::string& extension, const std::string& path, const ReadOptions& options,
  std::string& format)
{
  if (extension == "bvh")
  {
    auto reader = vtkSmartPointer<vtkMocapBVHReader>::New();
    reader->SetFileName(path.c_str());
    reader->SetFileUnits(options.FileUnits.c_str());
    reader->SetOutputUnits(options.LengthUnit.c_str());
    format = "BVH";
    return reader;
  }
  if (extension == "c3d")
  {
    auto reader = vtkSmartPointer<vtkMocapC3DReader>::New();
    reader->SetFileName(path.c_str());
    format = "C3D";
    return reader;
  }
  if (extension == "h5")
  {
    auto reader = vtkSmartPointer<vtkMocapHDF5Reader>::New();
    reader->SetFileName(path.c_str());
    reader->SetTakeName(options.TakeName.c_str());
    format = "HDF5";
    return reader;
  }
  if (extension == "trc")
  {
    auto reader = vtkSmartPointer<vtkMocapTRCReader>::New();
    reader->SetFileName(path.c_str());
    reader->SetOutputUnits(options.LengthUnit.c_str());
    format = "TRC";
    return reader;
  }
  if (extension == "csv" || extension == "tsv")
  {
    auto reader = vtkSmartPointer<vtkMocapSensorTableReader>::New();
    reader->SetFileName(path.c_str());
    reader->SetOutputUnits(options.LengthUnit.c_str());
    format = "SensorTable";
    return reader;
  }
  if (extension == "sto")
  {
    auto reader = vtkSmartPointer<vtkMocapOpenSimSTOReader>::New();
    reader->SetFileName(path.c_str());
    reader->SetOutputUnits(options.LengthUnit.c_str());
    format = "OpenSimSTO";
    return reader;
  }
  return nullptr;
}

// One writer per writable extension.
vtkSmartPointer<vtkAlgorithm> MakeWriter(
  const std::string& extension, const std::string& path, const LoadedTake& take)
{
  if (extension == "bvh")
  {
    auto writer = vtkSmartPointer<vtkMocapBVHWriter>::New();
    writer->SetFileName(path.c_str());
    writer->SetInputData(take.Take);
    return writer;
  }
  if (extension == "c3d")
  {
    auto writer = vtkSmartPointer<vtkMocapC3DWriter>::New();
    writer->SetFileName(path.c_str());
    writer->SetInputData(take.Take);
    if (take.Analog && take.Analog->GetNumberOfColumns() > 0)
    {
      writer->SetAnalogData(take.Analog);
    }
    return writer;
  }
  if (extension == "csv")
  {
    auto writer = vtkSmartPointer<vtkMocapCSVWriter>::New();
    writer->SetFileName(path.c_str());
    writer->SetInputData(take.Take);
    return writer;
  }
  if (extension == "h5")
  {
    auto writer = vtkSmartPointer<vtkMocapHDF5Writer>::New();
    writer->SetFileName(path.c_str());
    writer->SetInputData(take.Take);
    if (take.Analog)
    {
      writer->SetAnalogData(take.Analog);
    }
    return writer;
  }
  if (extension == "trc")
  {
    auto writer = vtkSmartPointer<vtkMocapTRCWriter>::New();
    writer->SetFileName(path.c_str());
    writer->SetInputData(take.Take);
    return writer;
  }
  return nullptr;
}

std::string Join(const std::vector<std::string>& items)
{
  std::string text;
  for (const auto& item : items)
  {
    text += (text.empty() ? "." : ", .") + item;
  }
  return text;
}
} // namespace

void AddReadOptions(CLI::App& cli, ReadOptions& options)
{
  cli.add_option("--units", options.LengthUnit, "convert lengths to this unit (mm, cm, m)");
  cli.add_option("--file-units", options.FileUnits,
    "the length unit of a BVH file, which does not record it (mm, cm, m, in, ft)");
  cli.add_option("--take", options.TakeName,
    "the take to read from a file that holds several (.h5; default: the first)");
}

std::string Extension(const std::string& path)
{
  const std::size_t slash = path.find_last_of('/');
  const std::size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
  {
    return std::string();
  }
  std::string extension = path.substr(dot + 1);
  std::transform(extension.begin(), extension.end(), extension.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

std::vector<std::string> ReadableExtensions()
{
  std::vector<std::string> known;
  std::string ignored;
  for (const char* e : { "bvh", "h5", "c3d", "trc", "sto", "csv", "tsv" })
  {
    if (MakeReader(e, "", ReadOptions(), ignored))
    {
      known.emplace_back(e);
    }
  }
  return known;
}

std::vector<std::string> WritableExtensions()
{
  std::vector<std::string> known;
  for (const char* e : { "h5", "csv", "c3d", "trc", "bvh" })
  {
    if (MakeWriter(e, "", LoadedTake()))
    {
      known.emplace_back(e);
    }
  }
  return known;
}

bool ReadTake(const std::string& path, const ReadOptions& options, LoadedTake& result,
  std::string& error, vtkCommand* progress)
{
  result = LoadedTake();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
  {
    error = path + ": no such file";
    return false;
  }
  if (std::filesystem::is_directory(path, ec))
  {
    error = path + ": is a directory, not a file";
    return false;
  }
  if (!std::filesystem::is_regular_file(path, ec))
  {
    // a named pipe would block the reader, a device would never end
    error = path + ": is not a regular file (a pipe, device or socket); not read";
    return false;
  }
  const std::string extension = Extension(path);
  vtkSmartPointer<vtkAlgorithm> reader = MakeReader(extension, path, options, result.Format);
  if (!reader)
  {
    error = path + ": unknown format '" + (extension.empty() ? "(no extension)" : extension) +
      "' (readable: " + Join(ReadableExtensions()) + ")";
    return false;
  }
  if (progress)
  {
    reader->AddObserver(vtkCommand::ProgressEvent, progress);
  }
  ClearVTKError();
  reader->Update();
  if (reader->GetErrorCode() != vtkErrorCode::NoError || !LastVTKError().empty())
  {
    error = LastVTKError().empty() ? path + ": cannot be read" : LastVTKError();
    return false;
  }
  result.Take = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0));
  if (reader->GetNumberOfOutputPorts() > 1)
  {
    result.Analog = vtkTable::SafeDownCast(reader->GetOutputDataObject(1));
  }
  if (auto* h5 = vtkMocapHDF5Reader::SafeDownCast(reader))
  {
    vtkStringArray* names = h5->GetTakeNames();
    for (vtkIdType i = 0; names && i < names->GetNumberOfValues(); ++i)
    {
      result.TakeNames.push_back(names->GetValue(i));
    }
    result.TakeName = h5->GetCurrentTakeName();
  }
  // Readers that know their units convert while reading; for the others (a take file that
  // already says its unit), convert here.
  if (!options.LengthUnit.empty() && vtkMocapTake::GetUnits(result.Take) != options.LengthUnit &&
    !vtkMocapTake::ConvertLengthUnits(result.Take, options.LengthUnit))
  {
    error = path + ": cannot convert lengths from '" + vtkMocapTake::GetUnits(result.Take) +
      "' to '" + options.LengthUnit + "' (known units: mm, cm, m, in, ft)";
    return false;
  }
  const std::string invalid = vtkMocapTake::Validate(result.Take);
  if (!invalid.empty())
  {
    error = path + ": the reader produced an invalid take: " + invalid;
    return false;
  }
  return true;
}

bool WriteTake(
  const LoadedTake& take, const std::string& path, std::string& error, vtkCommand* progress)
{
  const std::string extension = Extension(path);
  vtkSmartPointer<vtkAlgorithm> writer = MakeWriter(extension, path, take);
  if (!writer)
  {
    error = path + ": cannot write '" + (extension.empty() ? "(no extension)" : extension) +
      "' files (writable: " + Join(WritableExtensions()) + ")";
    return false;
  }
  if (progress)
  {
    writer->AddObserver(vtkCommand::ProgressEvent, progress);
  }
  ClearVTKError();
  auto* asWriter = vtkWriter::SafeDownCast(writer);
  const int ok = asWriter ? asWriter->Write() : (writer->Update(), 1);
  if (!ok || writer->GetErrorCode() != vtkErrorCode::NoError || !LastVTKError().empty())
  {
    error = LastVTKError().empty() ? path + ": cannot be written" : LastVTKError();
    return false;
  }
  return true;
}
} // namespace app
} // namespace mocap
