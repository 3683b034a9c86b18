// mocap-index IN OUT.png: the motion index of a take as a colour strip (Kihira & Saitoh), or
// its first or second derivative, and optionally the angle table as CSV.
#include "MocapApplication.h"
#include "MocapAtomicFile.h"
#include "MocapIndexView.h"
#include "MocapOutputs.h"
#include "MocapTakeIO.h"
#include "vtkMocapBodyMap.h"
#include "vtkMocapIndexDerivative.h"
#include "vtkMocapIndexStrip.h"
#include "vtkMocapKeyFrames.h"
#include "vtkMocapMotionIndex.h"
#include "vtkMocapTake.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include <algorithm>
#include <cstdio>
#include <iostream>

namespace
{
void WriteCSV(vtkImageData* index, vtkImageData* values, const std::string& valueName,
  const std::string& path)
{
  int dims[3];
  index->GetDimensions(dims);
  auto* names =
    vtkStringArray::SafeDownCast(index->GetFieldData()->GetAbstractArray("RowNames"));
  auto* array = vtkDoubleArray::SafeDownCast(values->GetPointData()->GetArray(valueName.c_str()));
  if (!names || !array)
  {
    throw mocap::app::InputError("no " + valueName + " values to write");
  }
  double spacing[3], origin[3];
  index->GetSpacing(spacing);
  index->GetOrigin(origin);
  std::string error;
  // The take's events (C3D foot strikes, ...) at their nearest frames, in a last column.
  mocap::index::IndexView view;
  std::vector<std::string> events(static_cast<std::size_t>(dims[0]));
  if (view.Bind(index, error))
  {
    for (const auto& e : view.Events())
    {
      std::string& cell = events[static_cast<std::size_t>(e.Frame)];
      cell += (cell.empty() ? "" : ";") +
        (e.Context.empty() || e.Context == "General" ? "" : e.Context + " ") + e.Label;
    }
  }
  error.clear();
  const bool withEvents =
    std::any_of(events.begin(), events.end(), [](const std::string& e) { return !e.empty(); });
  const bool ok = mocap::WriteStreamAtomically(
    path,
    [&](std::ostream& out, std::string&) {
      out << "Frame,Time";
      for (int r = 0; r < dims[1]; ++r)
      {
        out << "," << names->GetValue(r);
      }
      out << (withEvents ? ",Events" : "") << "\n";
      char buffer[64];
      for (int f = 0; f < dims[0]; ++f)
      {
        std::snprintf(buffer, sizeof(buffer), "%.17g", origin[0] + f * spacing[0]);
        out << f << "," << buffer;
        for (int r = 0; r < dims[1]; ++r)
        {
          const double v = array->GetValue(static_cast<vtkIdType>(r) * dims[0] + f);
          std::snprintf(buffer, sizeof(buffer), "%.17g", v);
          out << "," << (v == v ? buffer : "nan");
        }
        if (withEvents)
        {
          // Labels are plain words; quoted (RFC 4180) should one hold a comma or a quote.
          const std::string& e = events[static_cast<std::size_t>(f)];
          std::string quoted;
          for (char c : e)
          {
            quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
          }
          out << "," << (e.find_first_of(",\"\n") == std::string::npos ? e : "\"" + quoted + "\"");
        }
        out << "\n";
      }
      return true;
    },
    error);
  if (!ok)
  {
    throw mocap::app::InputError(path + ": " + error);
  }
}
} // namespace

int main(int argc, char** argv)
{
  CLI::App cli("Draw the motion index of a take: one row per body feature (right/left hand, "
               "elbow, waist, right/left knee, foot), one pixel column per frame, the feature "
               "angle coloured red (+90) - yellow (0) - green (-90); grey where data is missing.",
    "mocap-index");
  std::string input, output, csv, bodyMap, rows, mode = "paper", plane = "x", keyFrames;
  int derivative = 0, rowHeight = 8, width = 0;
  mocap::app::ReadOptions options;
  double velocityScale = 360.0, accelerationScale = 7200.0, window = 0.125;
  cli.add_option("IN", input, "the take (.bvh, .c3d, .trc, .h5, ...)")->required();
  bool explain = false;
  cli.add_option("OUT", output, "the picture to write (.png); not needed with --explain");
  cli.add_flag("--explain", explain,
    "print the body map chosen for IN (which marker or joint plays each role, and why a role "
    "is missing) and which rows can be drawn; with OUT, draw it too");
  cli.add_option("--csv", csv, "also write the values (angles, or the derivative) as CSV");
  cli.add_option("--derivative", derivative, "0 the index (default), 1 velocity, 2 acceleration")
    ->check(CLI::Range(0, 2));
  cli.add_option("--mode", mode, "derivative mode: paper (the paper's colour differences, "
                                 "default) or physical (deg/s, deg/s^2)")
    ->check(CLI::IsMember({ "paper", "physical" }));
  cli.add_option("--rows", rows,
    "comma-separated rows, as --explain names them, e.g. RightHand,LeftHand,Waist");
  cli.add_option("--plane-normal", plane,
       "x: angle with the reference sensor's yz-plane (default); y: elevation above the "
       "trunk's transverse plane; z: angle with the frontal plane")
    ->check(CLI::IsMember({ "x", "y", "z" }));
  cli.add_option("--row-height", rowHeight, "pixels per row (default 8)")
    ->check(CLI::Range(1, 4096));
  cli.add_option("--width", width,
       "bin frames into at most this many pixel columns, keeping the value of largest "
       "magnitude in each (default: one column per frame)")
    ->check(CLI::Range(0, 1 << 24));
  cli.add_option("--body-map", bodyMap, "a JSON body map (see Documentation/MotionIndex.md)");
  cli.add_option("--velocity-scale", velocityScale, "physical mode: deg/s coloured full red");
  cli.add_option("--acceleration-scale", accelerationScale,
    "physical mode: deg/s^2 coloured full red");
  cli.add_option("--smoothing", window, "physical mode: Savitzky-Golay window in seconds");
  cli.add_option("--key-frames", keyFrames, "also write the key frames (Frame,Time,Score) CSV");
  mocap::app::AddReadOptions(cli, options);
  return mocap::app::Run(cli, argc, argv, [&] {
    if (output.empty() && !explain)
    {
      throw mocap::app::UsageError("OUT is required (or give --explain)");
    }
    if (!output.empty() && mocap::app::Extension(output) != "png")
    {
      throw mocap::app::UsageError("OUT must be a .png file: " + output);
    }
    // issue 8 item 4: no output may be an input or another output
    mocap::app::CheckOutputs({ input, bodyMap }, { output, csv, keyFrames }, false,
      { "OUT", "--csv", "--key-frames" });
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

    vtkNew<vtkMocapBodyMap> map;
    if (!bodyMap.empty() && !map->ReadJSONFile(bodyMap.c_str()))
    {
      throw mocap::app::InputError(mocap::app::LastVTKError());
    }
    vtkNew<vtkMocapMotionIndex> index;
    index->SetInputData(loaded.Take);
    index->SetBodyMap(map);
    index->SetRows(rows.c_str());
    index->SetPlaneNormal(plane == "x" ? 0 : (plane == "y" ? 1 : 2));
    if (explain)
    {
      std::cout << input << "\n" << index->Explain(loaded.Take);
      if (output.empty())
      {
        return;
      }
    }
    mocap::app::ClearVTKError();
    index->Update();
    if (index->GetOutput()->GetNumberOfPoints() == 0)
    {
      std::string why = mocap::app::LastVTKError();
      if (why.rfind("no body map matches", 0) == 0 && bodyMap.empty())
      {
        why += "; give one with --body-map FILE";
      }
      throw mocap::app::InputError(input + ": " + why);
    }
    vtkSmartPointer<vtkImageData> result = index->GetOutput();
    std::string valueName = "Angle";
    vtkNew<vtkMocapIndexDerivative> first, second;
    for (vtkMocapIndexDerivative* d : { first.Get(), second.Get() })
    {
      d->SetMode(mode == "paper" ? vtkMocapIndexDerivative::PaperColour
                                 : vtkMocapIndexDerivative::Physical);
      d->SetVelocityScale(velocityScale);
      d->SetAccelerationScale(accelerationScale);
      d->SetSmoothingWindow(window);
    }
    if (derivative >= 1)
    {
      first->SetInputData(result);
      first->Update();
      result = first->GetOutput();
    }
    if (derivative == 2)
    {
      second->SetInputData(result);
      second->Update();
      result = second->GetOutput();
    }
    if (result->GetNumberOfPoints() == 0)
    {
      throw mocap::app::InputError(input + ": " + mocap::app::LastVTKError());
    }
    valueName = vtkMocapTake::GetFieldString(result->GetFieldData(), "ValueArray");

    vtkNew<vtkMocapIndexStrip> strip;
    strip->SetInputData(result);
    strip->SetRowHeight(rowHeight);
    strip->SetTargetWidth(width);
    strip->Update();
    std::string writeError;
    if (!mocap::app::WritePNG(strip->GetOutput(), output, writeError))
    {
      throw mocap::app::InputError(writeError);
    }
    if (!csv.empty())
    {
      WriteCSV(index->GetOutput(), result, valueName, csv);
    }
    if (!keyFrames.empty())
    {
      vtkNew<vtkMocapKeyFrames> keys;
      keys->SetInputData(index->GetOutput());
      keys->SetSmoothingWindow(window);
      keys->Update();
      vtkTable* table = keys->GetOutput();
      const bool written = mocap::WriteStreamAtomically(
        keyFrames,
        [table](std::ostream& out, std::string&) {
          out << "Frame,Time,Score\n";
          for (vtkIdType i = 0; i < table->GetNumberOfRows(); ++i)
          {
            out << table->GetValueByName(i, "Frame").ToString() << ","
                << table->GetValueByName(i, "Time").ToString() << ","
                << table->GetValueByName(i, "Score").ToString() << "\n";
          }
          return true;
        },
        writeError);
      if (!written)
      {
        throw mocap::app::InputError(keyFrames + ": " + writeError);
      }
    }
  });
}
