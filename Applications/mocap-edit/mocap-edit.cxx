// mocap-edit IN OUT ACTION...: cut, copy, paste, trim, resample and append, applied left to
// right with one clipboard (the library's vtkMocapEditList), then OUT written by extension.
// Every action is applied in memory before anything is written: a bad list writes nothing.
#include "MocapApplication.h"
#include "MocapTakeIO.h"
#include "vtkMocapEditList.h"

#include "vtkPolyData.h"
#include "vtkTable.h"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>

namespace
{
const std::set<std::string> Actions = { "copy", "cut", "paste", "trim", "resample", "append" };

std::string Quoted(const std::string& s)
{
  return s.find_first_of(" \t") == std::string::npos ? s : "\"" + s + "\"";
}

// Group the words after IN OUT into actions ("cut 1:2", "paste 5 clip.bvh").
std::vector<std::string> GroupActions(const std::vector<std::string>& words)
{
  std::vector<std::string> actions;
  for (std::size_t i = 0; i < words.size();)
  {
    const std::string& action = words[i];
    if (!Actions.count(action))
    {
      throw mocap::app::UsageError(
        "unknown action '" + action +
        "' (known: copy A:B, cut A:B, paste AT [FILE], trim A:B, resample HZ, append FILE)");
    }
    if (i + 1 >= words.size())
    {
      throw mocap::app::UsageError("'" + action + "' needs " +
                                   (action == "resample"
                                      ? "a frame rate"
                                      : (action == "append" ? "a FILE" : "a range or a position")));
    }
    std::size_t arguments = 1;
    if (action == "paste" && i + 2 < words.size() && !Actions.count(words[i + 2]))
    {
      arguments = 2;
    }
    std::string text = action;
    for (std::size_t k = 1; k <= arguments; ++k)
    {
      text += " " + Quoted(words[i + k]);
    }
    actions.push_back(text);
    i += 1 + arguments;
  }
  return actions;
}

// The FILE arguments of the actions (paste AT FILE, append FILE).
std::vector<std::string> ActionFiles(const std::vector<std::string>& words)
{
  std::vector<std::string> files;
  for (std::size_t i = 0; i < words.size(); ++i)
  {
    if (words[i] == "append" && i + 1 < words.size())
    {
      files.push_back(words[i + 1]);
    }
    if (words[i] == "paste" && i + 2 < words.size() && !Actions.count(words[i + 2]))
    {
      files.push_back(words[i + 2]);
    }
  }
  return files;
}

bool SameFile(const std::string& a, const std::string& b)
{
  std::error_code ec;
  return std::filesystem::equivalent(a, b, ec);
}
} // namespace

int main(int argc, char** argv)
{
  CLI::App cli("Edit a take: actions applied left to right with one clipboard, then OUT written "
               "by its extension (h5, c3d, bvh, trc, csv). Ranges A:B are frames A up to, not "
               "including, B; A, B and AT are frames from 0, or seconds of the take's own time "
               "with an 's' suffix (2.5s). Actions: copy A:B, cut A:B, paste AT [FILE], "
               "trim A:B, resample HZ, append FILE.",
               "mocap-edit");
  std::string input;
  std::string output;
  std::vector<std::string> words;
  std::string listFile;
  int blend = 10;
  bool noAlign = false;
  bool inPlace = false;
  mocap::app::ReadOptions options;
  cli.add_option("IN", input, "the take to edit")->required();
  cli
    .add_option("OUT", output,
                "the file to write (replaced atomically; never IN unless "
                "--in-place)")
    ->required();
  cli.add_option("ACTION", words, "the actions, e.g. cut 100:200 paste 50 resample 60");
  cli.add_option(
    "--list", listFile,
    "read the actions from FILE (one a line or separated by ';', '#' starts a comment), "
    "after those on the command line");
  cli.add_option("--blend", blend, "frames re-interpolated on each side of a seam (default 10)")
    ->check(CLI::Range(0, 100000));
  cli.add_flag("--no-align", noAlign,
               "paste, append and cut without turning and moving the frames so the root continues");
  cli.add_flag("--in-place", inPlace, "allow OUT to be IN (replaced only after a complete write)");
  cli.add_option("--units", options.LengthUnit, "convert lengths to this unit (mm, cm, m)");
  cli.add_option("--file-units", options.FileUnits,
                 "the length unit of BVH files, which do not record it (mm, cm, m, in, ft)");
  cli.add_option("--take", options.TakeName, "the take to read from a file that holds several");
  return mocap::app::Run(
    cli, argc, argv,
    [&]
    {
      const auto writable = mocap::app::WritableExtensions();
      if (std::find(writable.begin(), writable.end(), mocap::app::Extension(output)) ==
          writable.end())
      {
        std::string known;
        for (const auto& e : writable)
        {
          known += (known.empty() ? "." : ", .") + e;
        }
        throw mocap::app::UsageError(output + ": cannot write '" + mocap::app::Extension(output) +
                                     "' files (writable: " + known + ")");
      }
      const std::vector<std::string> actions = GroupActions(words);
      std::string listText;
      if (!listFile.empty())
      {
        std::ifstream in(listFile);
        if (!in)
        {
          throw mocap::app::InputError(listFile + ": cannot read the edit list");
        }
        std::stringstream ss;
        ss << in.rdbuf();
        listText = ss.str();
      }
      if (actions.empty() && listText.find_first_not_of(" \t\r\n") == std::string::npos)
      {
        throw mocap::app::UsageError("no actions given (e.g. cut 100:200, or --list FILE)");
      }
      // OUT must not be one of the inputs.
      if (SameFile(input, output) && !inPlace)
      {
        throw mocap::app::UsageError(output +
                                     ": is the input file; refusing to overwrite it "
                                     "(give --in-place to allow that)");
      }
      for (const auto& file : ActionFiles(words))
      {
        if (SameFile(file, output))
        {
          throw mocap::app::UsageError(output + ": is also a file the actions read (" + file + ")");
        }
      }
      if (!listFile.empty() && SameFile(listFile, output))
      {
        throw mocap::app::UsageError(output + ": is the edit list");
      }

      vtkNew<mocap::app::TerminalProgress> progress;
      progress->SetLabel("reading");
      mocap::app::LoadedTake loaded;
      std::string error;
      bool ok = mocap::app::ReadTake(input, options, loaded, error, progress);
      progress->Finish();
      if (!ok)
      {
        throw mocap::app::InputError(error);
      }
      vtkNew<vtkMocapEditList> list;
      list->SetBlendFrames(blend);
      list->SetAlign(!noAlign);
      if (!list->SetSource(loaded.Take, loaded.Analog))
      {
        throw mocap::app::InputError(input + ": " + list->GetLastError());
      }
      std::map<std::string, mocap::app::LoadedTake> clips;
      list->SetClipLoader(
        [&](const std::string& file, vtkSmartPointer<vtkPolyData>& take,
            vtkSmartPointer<vtkTable>& analog, std::string& why)
        {
          if (SameFile(file, output))
          {
            why = output + ": is also a file the actions read";
            return false;
          }
          auto found = clips.find(file);
          if (found == clips.end())
          {
            mocap::app::LoadedTake clip;
            if (!mocap::app::ReadTake(file, options, clip, why))
            {
              return false;
            }
            found = clips.emplace(file, clip).first;
          }
          take = found->second.Take;
          analog = found->second.Analog;
          return true;
        });
      auto report = [&](const std::string& action)
      {
        for (int n = 0; n < list->GetNumberOfLastNotes(); ++n)
        {
          std::cerr << "mocap-edit: " << action << ": " << list->GetLastNote(n) << "\n";
        }
      };
      for (std::size_t k = 0; k < actions.size(); ++k)
      {
        if (!list->ApplyAction(actions[k].c_str()))
        {
          throw mocap::app::InputError(input + ": action " + std::to_string(k + 1) + " (" +
                                       actions[k] + "): " + list->GetLastError() +
                                       "; nothing written");
        }
        report(actions[k]);
      }
      if (!listText.empty() && !list->ApplyActions(listText.c_str()))
      {
        throw mocap::app::InputError(listFile + ": " + list->GetLastError() + "; nothing written");
      }
      mocap::app::LoadedTake result;
      result.Take = list->GetOutput();
      result.Analog = list->GetAnalogOutput();
      result.Format = loaded.Format;
      progress->SetLabel("writing");
      ok = mocap::app::WriteTake(result, output, error, progress);
      progress->Finish();
      if (!ok)
      {
        throw mocap::app::InputError(error);
      }
    });
}
