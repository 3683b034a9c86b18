// mocap-info FILE [--json]: what a take holds, at a glance.
#include "MocapApplication.h"
#include "MocapTakeIO.h"
#include "MocapTakeArrays.h"
#include "vtkMocapBodyMap.h"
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
#include <cstdio>
#include <iomanip>
#include <iostream>

namespace
{
// `text` with every byte that is not part of a well-formed UTF-8 sequence (overlong forms,
// surrogates and code points above U+10FFFF included) written as the four characters \xHH, so
// that a Latin-1 file or joint name never makes the JSON output fail (issue 8).
std::string EscapeInvalidUTF8(const std::string& text)
{
  std::string out;
  const auto* s = reinterpret_cast<const unsigned char*>(text.data());
  const std::size_t n = text.size();
  for (std::size_t i = 0; i < n;)
  {
    const unsigned char c = s[i];
    std::size_t length = 0;
    unsigned long code = 0;
    if (c < 0x80)
    {
      length = 1;
      code = c;
    }
    else if (c >= 0xC2 && c <= 0xDF)
    {
      length = 2;
      code = c & 0x1F;
    }
    else if (c >= 0xE0 && c <= 0xEF)
    {
      length = 3;
      code = c & 0x0F;
    }
    else if (c >= 0xF0 && c <= 0xF4)
    {
      length = 4;
      code = c & 0x07;
    }
    bool valid = length > 0 && i + length <= n;
    for (std::size_t k = 1; valid && k < length; ++k)
    {
      valid = (s[i + k] & 0xC0) == 0x80;
      code = (code << 6) | (s[i + k] & 0x3F);
    }
    valid = valid &&
      !(length == 3 && (code < 0x800 || (code >= 0xD800 && code <= 0xDFFF))) &&
      !(length == 4 && (code < 0x10000 || code > 0x10FFFF));
    if (valid)
    {
      out.append(text, i, length);
      i += length;
    }
    else
    {
      char escaped[8];
      std::snprintf(escaped, sizeof(escaped), "\\x%02X", c);
      out += escaped;
      ++i;
    }
  }
  return out;
}

// Every string in `j` (values, not keys: those are ours) made valid UTF-8.
void EscapeStrings(nlohmann::json& j)
{
  if (j.is_string())
  {
    j = EscapeInvalidUTF8(j.get<std::string>());
  }
  else if (j.is_structured())
  {
    for (auto& item : j)
    {
      EscapeStrings(item);
    }
  }
}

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
  if (!loaded.TakeNames.empty())
  {
    j["take"] = loaded.TakeName;
    j["takes"] = loaded.TakeNames;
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
  if (j.contains("takes"))
  {
    std::string all;
    for (const auto& name : j["takes"])
    {
      all += (all.empty() ? "" : ", ") + name.get<std::string>();
    }
    line("takes", std::to_string(j["takes"].size()) + ": " + all);
    line("take shown", j["take"].get<std::string>() + " (choose another with --take NAME)");
  }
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
  mocap::app::AddReadOptions(cli, options);
  bool explain = false;
  cli.add_flag("--explain", explain,
    "also print the body map chosen for the take: which marker or joint plays each role of "
    "the body model, and why a role is missing");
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
    nlohmann::json summary = Summary(path, loaded);
    if (json)
    {
      EscapeStrings(summary);
      std::cout << summary.dump(2) << "\n";
    }
    else
    {
      PrintText(summary);
    }
    if (explain)
    {
      vtkNew<vtkMocapBodyMap> bodyMap; // Filters/Body: the same choice mocap-index makes
      std::cout << bodyMap->Describe(loaded.Take);
    }
  });
}
