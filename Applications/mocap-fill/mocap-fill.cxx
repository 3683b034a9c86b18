// mocap-fill IN OUT: fill the gaps of a take (Documentation/Interpolation.md) and write it by
// OUT's extension; prints a one-screen summary and, with --report, the gap table as CSV.
#include "MocapApplication.h"
#include "MocapAtomicFile.h"
#include "MocapGapFill.h"
#include "MocapOutputs.h"
#include "MocapTakeIO.h"
#include "vtkMocapGapFill.h"
#include "vtkMocapJointLimits.h"
#include "vtkMocapTake.h"

#include "vtkFieldData.h"
#include "vtkPolyData.h"
#include "vtkTable.h"
#include "vtkVariant.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>

namespace
{
std::string CsvField(const std::string& s)
{
  if (s.find_first_of(",\"\n") == std::string::npos)
  {
    return s;
  }
  std::string quoted = "\"";
  for (char c : s)
  {
    quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  }
  return quoted + "\"";
}

bool WriteReport(vtkTable* report, const std::string& path, std::string& error)
{
  return mocap::WriteAtomically(
    path,
    [&](const std::string& temporary, std::string& why)
    {
      std::ofstream out(temporary, std::ios::binary);
      out << "joint,first_frame,last_frame,frames,method,filled,note\n";
      for (vtkIdType r = 0; r < report->GetNumberOfRows(); ++r)
      {
        out << CsvField(report->GetValueByName(r, "Joint").ToString()) << ','
            << report->GetValueByName(r, "First").ToString() << ','
            << report->GetValueByName(r, "Last").ToString() << ','
            << report->GetValueByName(r, "Frames").ToString() << ','
            << report->GetValueByName(r, "Method").ToString() << ','
            << report->GetValueByName(r, "Filled").ToString() << ','
            << CsvField(report->GetValueByName(r, "Note").ToString()) << '\n';
      }
      out.flush();
      if (!out)
      {
        why = "cannot write " + temporary;
        return false;
      }
      return true;
    },
    error);
}
} // namespace

int main(int argc, char** argv)
{
  CLI::App cli("Fill the gaps of a take (missing samples, Valid 0) and write it; OUT's "
               "extension chooses the format. Filled samples get Valid 2.",
               "mocap-fill");
  std::string input, output, methodName = "auto", alphaText = "auto", reportPath;
  std::string limits = "none";
  long long maxGap = 0;
  mocap::app::ReadOptions options;
  cli.add_option("IN", input, "the take to read")->required();
  cli.add_option("OUT", output, "the file to write (never IN; replaced atomically)")->required();
  cli.add_option("--method", methodName, "auto|bezier|linear|spline|pchip|rigid|pca")
    ->capture_default_str();
  cli
    .add_option(
      "--alpha", alphaText,
      "Bezier alpha: a number, auto (velocity continuous at both ends) or fit (least squares "
      "on hidden stretches of the take)")
    ->capture_default_str();
  cli.add_option("--max-gap", maxGap, "skip gaps longer than this many frames (0: no limit)")
    ->capture_default_str();
  cli
    .add_option(
      "--limits", limits,
      "joint range-of-motion limits after the fill: none, default (AAOS normal values) or a "
      "JSON file of overrides (skeleton takes with orientations)")
    ->capture_default_str();
  cli.add_option("--report", reportPath, "write the gap table to this CSV file");
  cli.add_option("--units", options.LengthUnit, "convert lengths to this unit (mm, cm, m)");
  cli.add_option("--file-units", options.FileUnits,
                 "the length unit of a BVH file, which does not record it (mm, cm, m, in, ft)");
  cli.add_option("--take", options.TakeName, "the take to read from a file that holds several");
  return mocap::app::Run(
    cli, argc, argv,
    [&]
    {
      mocap::interp::Method method;
      if (!mocap::interp::MethodFromName(methodName, method))
      {
        throw mocap::app::UsageError("--method: unknown method '" + methodName + "'");
      }
      vtkNew<vtkMocapGapFill> fill;
      fill->SetMethod(static_cast<int>(method));
      if (alphaText == "auto")
      {
        fill->SetAlphaMode(vtkMocapGapFill::AlphaAuto);
      }
      else if (alphaText == "fit")
      {
        fill->SetAlphaMode(vtkMocapGapFill::AlphaFit);
      }
      else
      {
        std::size_t used = 0;
        double alpha = 0.0;
        try
        {
          alpha = std::stod(alphaText, &used);
        }
        catch (const std::exception&)
        {
          used = 0;
        }
        if (used != alphaText.size() || !std::isfinite(alpha))
        {
          throw mocap::app::UsageError("--alpha: '" + alphaText + "' is not a number, auto or fit");
        }
        fill->SetAlphaMode(vtkMocapGapFill::AlphaGiven);
        fill->SetAlpha(alpha);
      }
      if (maxGap < 0)
      {
        throw mocap::app::UsageError("--max-gap: must be 0 (no limit) or a number of frames");
      }
      fill->SetMaxGap(static_cast<vtkIdType>(maxGap));
      if (limits != "none" && limits != "default" && !std::filesystem::is_regular_file(limits))
      {
        throw mocap::app::UsageError("--limits: '" + limits + "' is not none, default or a file");
      }
      const auto writable = mocap::app::WritableExtensions();
      if (std::find(writable.begin(), writable.end(), mocap::app::Extension(output)) ==
          writable.end())
      {
        throw mocap::app::UsageError(output + ": cannot write '" + mocap::app::Extension(output) +
                                     "' files");
      }
      // No output may be an input (IN, the limits file) or the other output.
      mocap::app::CheckOutputs({ input, limits == "none" || limits == "default" ? "" : limits },
                               { output, reportPath }, false, { "OUT", "--report" });
      mocap::app::LoadedTake loaded;
      std::string error;
      vtkNew<mocap::app::TerminalProgress> progress;
      progress->SetLabel("reading");
      bool ok = mocap::app::ReadTake(input, options, loaded, error, progress);
      progress->Finish();
      if (!ok)
      {
        throw mocap::app::InputError(error);
      }
      mocap::app::ClearVTKError();
      fill->SetInputData(loaded.Take);
      fill->Update();
      const std::string fillError = mocap::app::LastVTKError();
      if (!fillError.empty())
      {
        throw mocap::app::InputError(input + ": " + fillError);
      }
      vtkTable* report = fill->GetReport();
      std::map<std::string, std::pair<long long, long long>> byMethod; // gaps, samples
      std::map<std::string, std::pair<long long, long long>> skipped;
      long long filledSamples = 0, skippedSamples = 0;
      for (vtkIdType r = 0; r < report->GetNumberOfRows(); ++r)
      {
        const long long n = report->GetValueByName(r, "Frames").ToLongLong();
        if (report->GetValueByName(r, "Filled").ToInt())
        {
          auto& m = byMethod[report->GetValueByName(r, "Method").ToString()];
          ++m.first;
          m.second += n;
          filledSamples += n;
        }
        else
        {
          auto& m = skipped[report->GetValueByName(r, "Note").ToString()];
          ++m.first;
          m.second += n;
          skippedSamples += n;
        }
      }
      loaded.Take = fill->GetOutput();
      std::string clampLine = "  clamped: none (--limits none)";
      if (limits != "none")
      {
        if (!vtkMocapTake::HasOrientation(loaded.Take))
        {
          clampLine = "  clamped: none (limits need a skeleton with orientations)";
        }
        else
        {
          vtkNew<vtkMocapJointLimits> clamp;
          clamp->SetLimitsFile(limits == "default" ? "" : limits.c_str());
          clamp->SetInputData(loaded.Take);
          mocap::app::ClearVTKError();
          clamp->Update();
          const std::string clampError = mocap::app::LastVTKError();
          if (!clampError.empty())
          {
            throw mocap::app::InputError(input + ": " + clampError);
          }
          loaded.Take = clamp->GetOutput();
          const long long samples = static_cast<long long>(
            vtkMocapTake::GetFieldDouble(loaded.Take->GetFieldData(), "ClampedSamples", 0));
          clampLine = "  clamped: " + std::to_string(clamp->GetReport()->GetNumberOfRows()) +
            " joint angles out of range, " + std::to_string(samples) + " samples moved";
        }
      }
      progress->SetLabel("writing");
      ok = mocap::app::WriteTake(loaded, output, error, progress);
      progress->Finish();
      if (!ok)
      {
        throw mocap::app::InputError(error);
      }
      if (!reportPath.empty() && !WriteReport(report, reportPath, error))
      {
        throw mocap::app::InputError(reportPath + ": " + error);
      }
      std::cout << input << ": " << report->GetNumberOfRows() << " gaps, " << filledSamples
                << " samples filled, " << skippedSamples << " skipped\n";
      for (const auto& m : byMethod)
      {
        std::cout << "  filled by " << m.first << ": " << m.second.first << " gaps, "
                  << m.second.second << " samples\n";
      }
      for (const auto& m : skipped)
      {
        std::cout << "  skipped (" << m.first << "): " << m.second.first << " gaps, "
                  << m.second.second << " samples\n";
      }
      std::cout << clampLine << "\n";
      std::cout << "wrote " << output << (reportPath.empty() ? "" : " and " + reportPath) << "\n";
    });
}
