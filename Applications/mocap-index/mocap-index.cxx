// mocap-index IN OUT.png: the motion index of a take as a colour strip (Kihira & Saitoh), or
// its first or second derivative, and optionally the angle table as CSV.
#include "MocapApplication.h"
#include "MocapIndexView.h"
#include "MocapOutputs.h"
#include "MocapTakeIO.h"
#include "vtkMocapBodyMap.h"
#include "vtkMocapIndexDerivative.h"
#include "vtkMocapIndexStrip.h"
#include "vtkMocapKeyFrames.h"
#include "vtkMocapMotionIndex.h"

#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include <algorithm>
#include <iostream>

namespace
{
// The values of `result` (the index, or a derivative of it) as a table: Frame, Time, one column
// per row, and the take's events (C3D foot strikes, ...) at their nearest frames in a last
// column when it has any. Written by the programs' one CSV writer (mocap::app::WriteTableCSV).
vtkSmartPointer<vtkTable> ValueTable(vtkImageData* result)
{
  mocap::index::IndexView view;
  std::string error;
  if (!view.Bind(result, error))
  {
    throw mocap::app::InputError(error);
  }
  const vtkIdType frames = view.Frames();
  auto table = vtkSmartPointer<vtkTable>::New();
  vtkNew<vtkIdTypeArray> frame;
  vtkNew<vtkDoubleArray> time;
  frame->SetName("Frame");
  time->SetName("Time");
  frame->SetNumberOfValues(frames);
  time->SetNumberOfValues(frames);
  for (vtkIdType f = 0; f < frames; ++f)
  {
    frame->SetValue(f, f);
    time->SetValue(f, view.FrameTime(f));
  }
  table->AddColumn(frame);
  table->AddColumn(time);
  for (int r = 0; r < view.Rows(); ++r)
  {
    vtkNew<vtkDoubleArray> column;
    column->SetName(view.RowNames()[static_cast<std::size_t>(r)].c_str());
    column->SetNumberOfValues(frames);
    std::copy_n(view.Values() + view.Index(0, r), frames, column->GetPointer(0));
    table->AddColumn(column);
  }
  const auto events = view.Events();
  if (!events.empty())
  {
    vtkNew<vtkStringArray> column;
    column->SetName("Events");
    column->SetNumberOfValues(frames);
    for (const auto& e : events)
    {
      // "Left Foot Strike"; the context alone where the label is empty (Walk1.c3d: "LHS")
      const std::string context = e.Context == "General" ? std::string() : e.Context;
      const std::string text =
        context + (context.empty() || e.Label.empty() ? "" : " ") + e.Label;
      std::string cell = column->GetValue(e.Frame);
      cell += (cell.empty() || text.empty() ? "" : ";") + text;
      column->SetValue(e.Frame, cell);
    }
    table->AddColumn(column);
  }
  return table;
}

// Run the pipeline that ends at `last`; on failure InputError "<input>: <the filter's message>"
// (with a pointer to --body-map when no built-in body map fits and `hint`).
void Run(vtkAlgorithm* last, const std::string& input, bool hint = false)
{
  mocap::app::ClearVTKError();
  if (!last->GetExecutive()->Update())
  {
    std::string why = mocap::app::LastVTKError();
    if (why.empty())
    {
      why = last->GetClassName() + std::string(" failed");
    }
    else if (hint && why.rfind("no body map matches", 0) == 0)
    {
      why += "; give one with --body-map FILE";
    }
    throw mocap::app::InputError(input + ": " + why);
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
    // One pipeline: index -> derivative(s) -> strip; key frames beside it from the index.
    vtkNew<vtkMocapIndexDerivative> first, second;
    for (vtkMocapIndexDerivative* d : { first.Get(), second.Get() })
    {
      d->SetMode(mode == "paper" ? vtkMocapIndexDerivative::PaperColour
                                 : vtkMocapIndexDerivative::Physical);
      d->SetVelocityScale(velocityScale);
      d->SetAccelerationScale(accelerationScale);
      d->SetSmoothingWindow(window);
    }
    first->SetInputConnection(index->GetOutputPort());
    second->SetInputConnection(first->GetOutputPort());
    vtkAlgorithm* values = derivative == 0
      ? static_cast<vtkAlgorithm*>(index)
      : (derivative == 1 ? static_cast<vtkAlgorithm*>(first) : second);
    vtkNew<vtkMocapIndexStrip> strip;
    strip->SetInputConnection(values->GetOutputPort());
    strip->SetRowHeight(rowHeight);
    strip->SetTargetWidth(width);
    Run(index, input, bodyMap.empty());
    Run(strip, input);

    std::string writeError;
    if (!mocap::app::WritePNG(strip->GetOutput(), output, writeError))
    {
      throw mocap::app::InputError(writeError);
    }
    if (!csv.empty() &&
      !mocap::app::WriteTableCSV(
        ValueTable(vtkImageData::SafeDownCast(values->GetOutputDataObject(0))), csv, writeError))
    {
      throw mocap::app::InputError(writeError);
    }
    if (!keyFrames.empty())
    {
      vtkNew<vtkMocapKeyFrames> keys;
      keys->SetInputConnection(index->GetOutputPort());
      keys->SetSmoothingWindow(window);
      Run(keys, input);
      if (!mocap::app::WriteTableCSV(keys->GetOutput(), keyFrames, writeError))
      {
        throw mocap::app::InputError(writeError);
      }
    }
  });
}
