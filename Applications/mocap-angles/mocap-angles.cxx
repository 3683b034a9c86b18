// mocap-angles IN OUT.csv: the take's joint angles (Documentation/JointAngles.md), one row per
// frame: frame,time then <Joint>.flexion,<Joint>.abduction,<Joint>.rotation in degrees, empty
// where a joint cannot be computed.
#include "MocapApplication.h"
#include "MocapAtomicFile.h"
#include "MocapOutputs.h"
#include "MocapTakeIO.h"
#include "vtkMocapJointAngles.h"

#include "vtkAbstractArray.h"
#include "vtkPolyData.h"
#include "vtkTable.h"
#include "vtkVariant.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

int main(int argc, char** argv)
{
  CLI::App cli("Write the joint angles of a take (hips, knees, ankles, shoulders, elbows; ISB "
               "joint coordinate systems, degrees) as a CSV table, one row per frame.",
               "mocap-angles");
  std::string input, output, source = "auto";
  mocap::app::ReadOptions options;
  cli.add_option("IN", input, "the take to read")->required();
  cli.add_option("OUT", output, "the CSV file to write (replaced atomically)")->required();
  cli
    .add_option("--source", source,
                "segment frames from: auto, skeleton (joint orientations), markers (Plug-in-Gait)")
    ->capture_default_str();
  cli.add_option("--file-units", options.FileUnits,
                 "the length unit of a BVH file, which does not record it (mm, cm, m, in, ft)");
  cli.add_option("--take", options.TakeName, "the take to read from a file that holds several");
  return mocap::app::Run(
    cli, argc, argv,
    [&]
    {
      vtkNew<vtkMocapJointAngles> angles;
      if (source == "auto")
      {
        angles->SetSource(vtkMocapJointAngles::Auto);
      }
      else if (source == "skeleton")
      {
        angles->SetSource(vtkMocapJointAngles::Skeleton);
      }
      else if (source == "markers")
      {
        angles->SetSource(vtkMocapJointAngles::Markers);
      }
      else
      {
        throw mocap::app::UsageError("--source: '" + source + "' is not auto, skeleton or markers");
      }
      if (mocap::app::Extension(output) != "csv")
      {
        throw mocap::app::UsageError(output + ": OUT must be a .csv file");
      }
      mocap::app::CheckOutputs({ input }, { output }, false, { "OUT" });
      mocap::app::LoadedTake loaded;
      std::string error;
      vtkNew<mocap::app::TerminalProgress> progress;
      progress->SetLabel("reading");
      const bool ok = mocap::app::ReadTake(input, options, loaded, error, progress);
      progress->Finish();
      if (!ok)
      {
        throw mocap::app::InputError(error);
      }
      mocap::app::ClearVTKError();
      angles->SetInputData(loaded.Take);
      angles->Update();
      const std::string problem = mocap::app::LastVTKError();
      if (!problem.empty())
      {
        throw mocap::app::InputError(input + ": " + problem);
      }
      vtkTable* table = angles->GetOutput();
      long long computed = 0, cells = 0;
      if (!mocap::WriteAtomically(
            output,
            [&](const std::string& temporary, std::string& why)
            {
              std::ofstream out(temporary, std::ios::binary);
              for (vtkIdType c = 0; c < table->GetNumberOfColumns(); ++c)
              {
                out << (c ? "," : "") << table->GetColumnName(c);
              }
              out << '\n';
              char buffer[64];
              for (vtkIdType r = 0; r < table->GetNumberOfRows(); ++r)
              {
                out << table->GetValue(r, 0).ToString();
                std::snprintf(buffer, sizeof buffer, ",%.9g", table->GetValue(r, 1).ToDouble());
                out << buffer;
                for (vtkIdType c = 2; c < table->GetNumberOfColumns(); ++c)
                {
                  const double v = table->GetValue(r, c).ToDouble();
                  ++cells;
                  if (std::isfinite(v))
                  {
                    ++computed;
                    std::snprintf(buffer, sizeof buffer, ",%.6f", v);
                    out << buffer;
                  }
                  else
                  {
                    out << ',';
                  }
                }
                out << '\n';
              }
              out.flush();
              if (!out)
              {
                why = "cannot write " + temporary;
                return false;
              }
              return true;
            },
            error))
      {
        throw mocap::app::InputError(output + ": " + error);
      }
      std::cout << input << ": " << table->GetNumberOfRows() << " frames, " << computed << " of "
                << cells << " angle values computed; wrote " << output << "\n";
    });
}
