// mocap-info FILE [--json]: what a take holds, at a glance.
#include "MocapApplication.h"
#include "MocapTakeIO.h"
#include "MocapTakeArrays.h"
#include "vtkMocapTake.h"

#include "vtkAbstractArray.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <iomanip>
#include <iostream>

namespace
{
// Events where a reader keeps them: string array EventLabels and numeric EventTimes (seconds).
nlohmann::json Events(vtkPolyData* take)
{
  nlohmann::json events = nlohmann::json::array();
  vtkFieldData* fd = take->GetFieldData();
  auto* labels = vtkStringArray::SafeDownCast(fd->GetAbstractArray("EventLabels"));
  auto* times = vtkDataArray::SafeDownCast(fd->GetAbstractArray("EventTimes"));
  if (labels && times)
  {
    const vtkIdType n = std::min(labels->GetNumberOfValues(), times->GetNumberOfTuples());
    for (vtkIdType i = 0; i < n; ++i)
    {
      events.push_back({ { "label", labels->GetValue(i) }, { "time", times->GetTuple1(i) } });
    }
  }
  return events;
}

nlohmann::json Summary(const std::string& path, const mocap::app::LoadedTake& loaded)
{
  vtkPolyData* take = loaded.Take;
  const int joints = vtkMocapTake::GetNumberOfJoints(take);
  const vtkIdType frames = vtkMocapTake::GetNumberOfFrames(take);
  const double rate = vtkMocapTake::GetFrameRate(take);
  nlohmann::json j;
  j["file"] = path;
  j["format"] = loaded.Format;
  j["frames"] = frames;
  j["frame_rate"] = rate;
  j["duration"] = frames / rate;
  j["start_time"] = vtkMocapTake::GetStartTime(take);
  j["units"] = vtkMocapTake::GetUnits(take);
  j["up_axis"] = vtkMocapTake::GetUpAxis(take);
  nlohmann::json list = nlohmann::json::array();
  for (int i = 0; i < joints; ++i)
  {
    const int parent = vtkMocapTake::GetJointParent(take, i);
    list.push_back({ { "name", vtkMocapTake::GetJointName(take, i) },
      { "parent",
        parent < 0 ? nlohmann::json(nullptr)
                   : nlohmann::json(vtkMocapTake::GetJointName(take, parent)) } });
  }
  j["joints"] = list;
  j["has_orientation"] = vtkMocapTake::HasOrientation(take);
  j["missing_samples"] = vtkMocapTake::GetNumberOfMissingSamples(take);
  // Valid 2: made by a filter (mocap-fill's gap fill and joint limits); the limits' own count
  // where the file kept it.
  long long made = 0;
  if (auto* valid = take->GetPointData()->GetArray(mocap::arrays::Valid))
  {
    for (vtkIdType i = 0; i < valid->GetNumberOfTuples(); ++i)
    {
      made += valid->GetTuple1(i) == mocap::Filled;
    }
  }
  j["filled_samples"] = made;
  if (take->GetFieldData()->GetAbstractArray("ClampedSamples"))
  {
    j["clamped_samples"] = static_cast<long long>(
      vtkMocapTake::GetFieldDouble(take->GetFieldData(), "ClampedSamples", 0));
  }
  if (loaded.Analog)
  {
    // the first column is the time of each analog sample
    j["analog_channels"] = std::max<vtkIdType>(0, loaded.Analog->GetNumberOfColumns() - 1);
  }
  nlohmann::json events = Events(take);
  if (!events.empty())
  {
    j["events"] = events;
  }
  return j;
}

void PrintText(const nlohmann::json& j)
{
  auto line = [](const char* key, const std::string& value) {
    std::cout << std::left << std::setw(17) << key << value << "\n";
  };
  auto number = [](double v) {
    std::ostringstream s;
    s << std::setprecision(10) << v;
    return s.str();
  };
  const long long frames = j["frames"];
  const long long samples = frames * static_cast<long long>(j["joints"].size());
  line("file", j["file"]);
  line("format", j["format"]);
  line("frames", std::to_string(frames));
  line("frame rate", number(j["frame_rate"]) + " Hz");
  line("duration", number(j["duration"]) + " s");
  line("start time", number(j["start_time"]) + " s");
  const std::string units = j["units"];
  line("length units", units.empty() ? "not recorded by the file" : units);
  line("up axis", j["up_axis"]);
  line("orientations", j["has_orientation"] ? "yes" : "no");
  line("missing samples",
    std::to_string(static_cast<long long>(j["missing_samples"])) + " of " +
      std::to_string(samples));
  line("filled samples", std::to_string(static_cast<long long>(j["filled_samples"])) +
      " (Valid 2: made by mocap-fill, or moved by its joint limits)");
  if (j.contains("clamped_samples"))
  {
    line("clamped samples", std::to_string(static_cast<long long>(j["clamped_samples"])));
  }
  if (j.contains("analog_channels"))
  {
    line("analog channels", std::to_string(static_cast<long long>(j["analog_channels"])));
  }
  if (j.contains("events"))
  {
    std::cout << "events (" << j["events"].size() << "):\n";
    for (const auto& e : j["events"])
    {
      // event times are single precision in C3D: 7 significant digits are all there is
      std::ostringstream time;
      time << std::setprecision(7) << e["time"].get<double>();
      std::cout << "  " << std::left << std::setw(12) << e["label"].get<std::string>() << " "
                << time.str() << " s\n";
    }
  }
  std::cout << "joints (" << j["joints"].size() << "):\n";
  int index = 0;
  for (const auto& joint : j["joints"])
  {
    std::cout << "  " << std::right << std::setw(4) << index++ << "  " << std::left
              << std::setw(24) << joint["name"].get<std::string>()
              << (joint["parent"].is_null()
                       ? std::string("(root)")
                       : "parent " + joint["parent"].get<std::string>())
              << "\n";
  }
}
} // namespace

int main(int argc, char** argv)
{
  CLI::App cli("Print what a take holds: format, frames, rate, duration, joints or markers, "
               "units, orientations, missing samples.",
    "mocap-info");
  std::string path;
  bool json = false;
  mocap::app::ReadOptions options;
  cli.add_option("FILE", path, "the take to describe (.bvh, .h5, ...)")->required();
  cli.add_flag("--json", json, "print one JSON object instead of text");
  cli.add_option("--units", options.LengthUnit, "convert lengths to this unit (mm, cm, m)");
  cli.add_option("--file-units", options.FileUnits,
    "the length unit of a BVH file, which does not record it (mm, cm, m, in, ft)");
  cli.add_option("--take", options.TakeName, "the take to read from a file that holds several");
  return mocap::app::Run(cli, argc, argv, [&] {
    mocap::app::LoadedTake loaded;
    std::string error;
    vtkNew<mocap::app::TerminalProgress> progress;
    progress->SetLabel("reading");
    const bool ok = mocap::app::ReadTake(path, options, loaded, error, progress);
    progress->Finish();
    if (!ok)
    {
      throw mocap::app::InputError(error);
    }
    const nlohmann::json summary = Summary(path, loaded);
    if (json)
    {
      std::cout << summary.dump(2) << "\n";
    }
    else
    {
      PrintText(summary);
    }
  });
}
