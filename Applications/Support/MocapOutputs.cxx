#include "MocapOutputs.h"

#include "MocapApplication.h"
#include "MocapAtomicFile.h"
#include "MocapCSVTable.h"

#include "vtkAbstractArray.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkTable.h"

#include <filesystem>

namespace mocap
{
namespace app
{
bool SameFile(const std::string& a, const std::string& b)
{
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec))
  {
    return fs::equivalent(a, b, ec);
  }
  const fs::path left = fs::weakly_canonical(fs::absolute(a, ec), ec);
  const fs::path right = fs::weakly_canonical(fs::absolute(b, ec), ec);
  return left.lexically_normal() == right.lexically_normal();
}

void CheckOutputs(const std::vector<std::string>& inputs, const std::vector<std::string>& outputs,
  bool overwriteInputs, const std::vector<std::string>& optionNames)
{
  auto label = [&](std::size_t i) {
    return i < optionNames.size() && !optionNames[i].empty() ? " (" + optionNames[i] + ")"
                                                            : std::string();
  };
  for (std::size_t o = 0; o < outputs.size(); ++o)
  {
    if (outputs[o].empty())
    {
      continue;
    }
    for (const std::string& input : inputs)
    {
      if (!overwriteInputs && !input.empty() && SameFile(outputs[o], input))
      {
        throw UsageError(outputs[o] + label(o) + ": is the input file " + input +
          "; refusing to overwrite it");
      }
    }
    for (std::size_t other = 0; other < o; ++other)
    {
      if (!outputs[other].empty() && SameFile(outputs[o], outputs[other]))
      {
        throw UsageError(outputs[o] + label(o) + ": is also the output " + outputs[other] +
          label(other) + "; give each output its own file");
      }
    }
  }
}

bool WriteTableCSV(vtkTable* table, const std::string& path, std::string& error)
{
  if (!table)
  {
    error = path + ": no table to write";
    return false;
  }
  const vtkIdType columns = table->GetNumberOfColumns();
  const vtkIdType rows = table->GetNumberOfRows();
  std::string why;
  const bool ok = mocap::WriteStreamAtomically(
    path,
    [&](std::ostream& out, std::string&) {
      std::string line;
      for (vtkIdType c = 0; c < columns; ++c)
      {
        vtkAbstractArray* column = table->GetColumn(c);
        const std::string name = column->GetName() ? column->GetName() : "";
        const int components = column->GetNumberOfComponents();
        for (int k = 0; k < components; ++k)
        {
          line += (line.empty() ? "" : ",") +
            csv::Field(components == 1 ? name : name + "[" + std::to_string(k) + "]");
        }
      }
      out << line << "\n";
      for (vtkIdType r = 0; r < rows && out; ++r)
      {
        line.clear();
        for (vtkIdType c = 0; c < columns; ++c)
        {
          vtkAbstractArray* column = table->GetColumn(c);
          auto* numbers = vtkDataArray::SafeDownCast(column);
          const int components = column->GetNumberOfComponents();
          for (int k = 0; k < components; ++k)
          {
            if (c > 0 || k > 0)
            {
              line += ',';
            }
            line += numbers ? csv::Number(numbers->GetComponent(r, k))
                            : csv::Field(column->GetVariantValue(r * components + k).ToString());
          }
        }
        out << line << "\n";
      }
      return true;
    },
    why);
  if (!ok)
  {
    error = path + ": " + why;
  }
  return ok;
}

bool WritePNG(vtkImageData* image, const std::string& path, std::string& error)
{
  std::string why;
  const bool ok = mocap::WriteAtomically(
    path,
    [image](const std::string& temporary, std::string& problem) {
      vtkNew<vtkPNGWriter> writer;
      writer->SetInputData(image);
      writer->SetFileName(temporary.c_str());
      writer->Write();
      if (writer->GetErrorCode() != 0)
      {
        problem = "writing the PNG failed (disk full?)";
        return false;
      }
      return true;
    },
    why);
  if (!ok)
  {
    error = path + ": " + why;
  }
  return ok;
}
} // namespace app
} // namespace mocap
