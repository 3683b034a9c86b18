#include "vtkMocapEditList.h"

#include "MocapEditKernels.h"
#include "MocapTakeSplice.h"
#include "MocapTakeView.h"
#include "vtkMocapTake.h"

#include "vtkMocapGapFill.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkTable.h"

#include <cctype>
#include <sstream>

vtkStandardNewMacro(vtkMocapEditList);

namespace
{
struct State
{
  mocap::edit::Clip Take;
  mocap::edit::Clip Clipboard;
  std::string Text; // the action that made this state ("" for the source)
};

std::vector<std::string> Words(const std::string& line)
{
  std::vector<std::string> words;
  std::string word;
  bool quoted = false;
  bool any = false;
  for (char c : line)
  {
    if (c == '"')
    {
      quoted = !quoted;
      any = true;
    }
    else if (!quoted && std::isspace(static_cast<unsigned char>(c)))
    {
      if (any)
      {
        words.push_back(word);
      }
      word.clear();
      any = false;
    }
    else
    {
      word += c;
      any = true;
    }
  }
  if (any)
  {
    words.push_back(word);
  }
  return words;
}

std::string Quoted(const std::string& s)
{
  return s.find_first_of(" \t") == std::string::npos && !s.empty() ? s : "\"" + s + "\"";
}
} // namespace

struct vtkMocapEditList::Internals
{
  std::vector<State> States; // States[0] is the source
  std::size_t Current = 0;
  std::string LastError;
  mocap::edit::EditReport LastReport;
  ClipLoader Loader;

  const State* Now() const { return this->States.empty() ? nullptr : &this->States[this->Current]; }
};

vtkMocapEditList::vtkMocapEditList()
  : Internal(new Internals)
{
}

vtkMocapEditList::~vtkMocapEditList() = default;

void vtkMocapEditList::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "BlendFrames: " << this->BlendFrames << "\n";
  os << indent << "Align: " << this->Align << "\n";
  os << indent << "Steps: " << this->GetNumberOfSteps() << " (" << this->GetNumberOfRedoSteps()
     << " to redo)\n";
}

bool vtkMocapEditList::SetSource(vtkPolyData* take, vtkTable* analog)
{
  mocap::TakeView view;
  std::string error;
  if (!take || !view.Bind(take, error))
  {
    this->Internal->LastError = take ? "the source is not a take: " + error : "no source take";
    return false;
  }
  State s;
  s.Take.Take = take;
  s.Take.Analog = analog;
  this->Internal->States.assign(1, s);
  this->Internal->Current = 0;
  this->Internal->LastError.clear();
  this->Internal->LastReport = mocap::edit::EditReport();
  this->Modified();
  return true;
}

namespace
{
// Apply one parsed action to `from`, giving `to`.
bool Perform(const std::vector<std::string>& w, const State& from, State& to,
             const mocap::edit::EditSettings& settings, const vtkMocapEditList::ClipLoader& loader,
             vtkPolyData* givenTake, vtkTable* givenAnalog, mocap::edit::EditReport& report,
             std::string& error)
{
  using namespace mocap::edit;
  vtkPolyData* take = from.Take.Take;
  const long long F = vtkMocapTake::GetNumberOfFrames(take);
  const double rate = vtkMocapTake::GetFrameRate(take);
  const double start = vtkMocapTake::GetStartTime(take);
  const std::string& action = w[0];
  to = from;
  auto needs = [&](std::size_t lo, std::size_t hi, const char* usage)
  {
    if (w.size() < lo || w.size() > hi)
    {
      error = "'" + action + "' takes " + usage;
      return false;
    }
    return true;
  };
  auto range = [&](FrameRange& r)
  {
    FramePosition a, b;
    return ParseRange(w[1], a, b, error) && ResolveRange(a, b, F, start, rate, r, error);
  };
  if (action == "copy" || action == "cut" || action == "trim")
  {
    FrameRange r;
    if (!needs(2, 2, "a range A:B (e.g. 120:240 or 1s:2.5s)") || !range(r))
    {
      return false;
    }
    if (action != "trim")
    {
      EditReport ignored;
      if (!ExtractFrames(from.Take, r, to.Clipboard, ignored, error))
      {
        return false;
      }
    }
    if (action == "copy")
    {
      return true;
    }
    if (action == "trim")
    {
      return ExtractFrames(from.Take, r, to.Take, report, error);
    }
    return RemoveFrames(from.Take, r, settings, to.Take, report, error);
  }
  if (action == "paste")
  {
    if (!needs(2, 3, "a position AT and optionally a FILE (paste AT [FILE])"))
    {
      return false;
    }
    FramePosition at;
    long long frame = 0;
    if (!ParsePosition(w[1], at, error) || !ResolveInsertion(at, F, start, rate, frame, error))
    {
      return false;
    }
    Clip clip;
    if (w.size() == 3)
    {
      if (givenTake)
      {
        clip.Take = givenTake;
        clip.Analog = givenAnalog;
      }
      else if (!loader)
      {
        error = "paste from a file needs a clip loader (give the take with PasteTake)";
        return false;
      }
      else if (!loader(w[2], clip.Take, clip.Analog, error))
      {
        return false;
      }
    }
    else
    {
      if (!from.Clipboard.Take)
      {
        error = "paste: the clipboard is empty (copy or cut a range first, or give a FILE)";
        return false;
      }
      clip = from.Clipboard;
    }
    return InsertTake(from.Take, clip, frame, settings, to.Take, report, error);
  }
  if (action == "append")
  {
    if (!needs(2, 2, "a FILE (append FILE)"))
    {
      return false;
    }
    Clip clip;
    if (givenTake)
    {
      clip.Take = givenTake;
      clip.Analog = givenAnalog;
    }
    else if (!loader)
    {
      error = "append needs a clip loader (give the take with Append)";
      return false;
    }
    else if (!loader(w[1], clip.Take, clip.Analog, error))
    {
      return false;
    }
    return InsertTake(from.Take, clip, F, settings, to.Take, report, error);
  }
  if (action == "fill")
  {
    // The frames A..B-1 of every joint re-interpolated from the frames around them
    // (vtkMocapGapFill's frame-range mode, its default method); Valid 2 there.
    FrameRange r;
    if (!needs(2, 2, "a range A:B (e.g. 120:240 or 1s:2.5s)") || !range(r))
    {
      return false;
    }
    if (r.Begin < 1 || r.End > F - 1)
    {
      error = "fill " + w[1] + ": the range needs a frame before and after it (frames 1 to " +
        std::to_string(F - 1) + ")";
      return false;
    }
    vtkNew<vtkMocapGapFill> fill;
    fill->SetInputData(take);
    fill->SetFrameRange(r.Begin, r.End - 1);
    fill->Update();
    vtkPolyData* filled = fill->GetOutput();
    if (vtkMocapTake::GetNumberOfFrames(filled) != F)
    {
      error = "fill " + w[1] + ": the gap filler failed";
      return false;
    }
    auto result = vtkSmartPointer<vtkPolyData>::New();
    result->ShallowCopy(filled);
    AppendHistory(result, "fill " + std::to_string(r.Begin) + ":" + std::to_string(r.End));
    to.Take.Take = result;
    report.Seams.push_back(r.Begin);
    return true;
  }
  if (action == "resample")
  {
    if (!needs(2, 2, "a frame rate in Hz (resample 60)"))
    {
      return false;
    }
    char* end = nullptr;
    const double hz = std::strtod(w[1].c_str(), &end);
    if (end != w[1].c_str() + w[1].size() || !(hz > 0) || hz > 1e6)
    {
      error = "resample: '" + w[1] + "' is not a frame rate in Hz";
      return false;
    }
    return ResampleTake(from.Take, hz, to.Take, report, error);
  }
  error = "unknown action '" + action + "' (known: copy A:B, cut A:B, paste AT [FILE], " +
    "trim A:B, fill A:B, resample HZ, append FILE)";
  return false;
}
} // namespace

bool vtkMocapEditList::ApplyAction(const char* text)
{
  Internals& in = *this->Internal;
  in.LastError.clear();
  const State* now = in.Now();
  if (!now)
  {
    in.LastError = "no source take (call SetSource first)";
    return false;
  }
  const std::vector<std::string> w = Words(text ? text : "");
  if (w.empty())
  {
    in.LastError = "empty action";
    return false;
  }
  mocap::edit::EditSettings settings;
  settings.BlendFrames = this->BlendFrames;
  settings.Align = this->Align;
  State next;
  mocap::edit::EditReport report;
  std::string error;
  if (!Perform(w, *now, next, settings, in.Loader, nullptr, nullptr, report, error))
  {
    in.LastError = error;
    return false;
  }
  std::string canonical;
  for (const auto& word : w)
  {
    canonical += (canonical.empty() ? "" : " ") + Quoted(word);
  }
  next.Text = canonical;
  in.States.resize(in.Current + 1);
  in.States.push_back(next);
  in.Current = in.States.size() - 1;
  in.LastReport = report;
  this->Modified();
  return true;
}

bool vtkMocapEditList::ApplyActions(const char* text)
{
  // All or nothing: remember where the list stood and go back there on a failure.
  Internals& in = *this->Internal;
  const std::vector<State> saved = in.States;
  const std::size_t savedCurrent = in.Current;
  std::stringstream ss(text ? text : "");
  std::string line;
  int number = 0;
  while (std::getline(ss, line))
  {
    ++number;
    std::stringstream parts(line);
    std::string action;
    while (std::getline(parts, action, ';'))
    {
      const auto hash = action.find('#');
      if (hash != std::string::npos)
      {
        action = action.substr(0, hash);
      }
      if (Words(action).empty())
      {
        continue;
      }
      if (!this->ApplyAction(action.c_str()))
      {
        const std::string error =
          "line " + std::to_string(number) + " (" + action + "): " + in.LastError;
        in.States = saved;
        in.Current = savedCurrent;
        in.LastError = error;
        return false;
      }
    }
  }
  return true;
}

bool vtkMocapEditList::Copy(const char* range)
{
  return this->ApplyAction((std::string("copy ") + (range ? range : "")).c_str());
}

bool vtkMocapEditList::Cut(const char* range)
{
  return this->ApplyAction((std::string("cut ") + (range ? range : "")).c_str());
}

bool vtkMocapEditList::Trim(const char* range)
{
  return this->ApplyAction((std::string("trim ") + (range ? range : "")).c_str());
}

bool vtkMocapEditList::Fill(const char* range)
{
  return this->ApplyAction((std::string("fill ") + (range ? range : "")).c_str());
}

bool vtkMocapEditList::Paste(const char* at)
{
  return this->ApplyAction((std::string("paste ") + (at ? at : "")).c_str());
}

bool vtkMocapEditList::Resample(double frameRate)
{
  std::ostringstream os;
  os.precision(17);
  os << "resample " << frameRate;
  return this->ApplyAction(os.str().c_str());
}

bool vtkMocapEditList::PasteTake(const char* at, vtkPolyData* take, vtkTable* analog,
                                 const char* label)
{
  Internals& in = *this->Internal;
  const ClipLoader saved = in.Loader;
  in.Loader = [take, analog](const std::string&, vtkSmartPointer<vtkPolyData>& t,
                             vtkSmartPointer<vtkTable>& a, std::string& error)
  {
    if (!take)
    {
      error = "no take to paste";
      return false;
    }
    t = take;
    a = analog;
    return true;
  };
  const bool ok = this->ApplyAction(
    (std::string("paste ") + (at ? at : "") + " " + Quoted(label && *label ? label : "take"))
      .c_str());
  in.Loader = saved;
  return ok;
}

bool vtkMocapEditList::Append(vtkPolyData* take, vtkTable* analog, const char* label)
{
  Internals& in = *this->Internal;
  const ClipLoader saved = in.Loader;
  in.Loader = [take, analog](const std::string&, vtkSmartPointer<vtkPolyData>& t,
                             vtkSmartPointer<vtkTable>& a, std::string& error)
  {
    if (!take)
    {
      error = "no take to append";
      return false;
    }
    t = take;
    a = analog;
    return true;
  };
  const bool ok = this->ApplyAction(("append " + Quoted(label && *label ? label : "take")).c_str());
  in.Loader = saved;
  return ok;
}

bool vtkMocapEditList::Undo()
{
  if (!this->CanUndo())
  {
    return false;
  }
  --this->Internal->Current;
  this->Modified();
  return true;
}

bool vtkMocapEditList::Redo()
{
  if (!this->CanRedo())
  {
    return false;
  }
  ++this->Internal->Current;
  this->Modified();
  return true;
}

bool vtkMocapEditList::CanUndo()
{
  return this->Internal->Current > 0;
}

bool vtkMocapEditList::CanRedo()
{
  return this->Internal->Current + 1 < this->Internal->States.size();
}

int vtkMocapEditList::GetNumberOfSteps()
{
  return static_cast<int>(this->Internal->Current);
}

int vtkMocapEditList::GetNumberOfRedoSteps()
{
  return this->Internal->States.empty()
    ? 0
    : static_cast<int>(this->Internal->States.size() - 1 - this->Internal->Current);
}

std::string vtkMocapEditList::GetStepText(int i)
{
  if (i < 0 || i >= this->GetNumberOfSteps())
  {
    return std::string();
  }
  return this->Internal->States[static_cast<std::size_t>(i) + 1].Text;
}

std::string vtkMocapEditList::ToText()
{
  std::string text;
  for (int i = 0; i < this->GetNumberOfSteps(); ++i)
  {
    text += this->GetStepText(i) + "\n";
  }
  return text;
}

vtkPolyData* vtkMocapEditList::GetOutput()
{
  const State* s = this->Internal->Now();
  return s ? s->Take.Take.GetPointer() : nullptr;
}

vtkTable* vtkMocapEditList::GetAnalogOutput()
{
  const State* s = this->Internal->Now();
  return s ? s->Take.Analog.GetPointer() : nullptr;
}

vtkPolyData* vtkMocapEditList::GetClipboard()
{
  const State* s = this->Internal->Now();
  return s ? s->Clipboard.Take.GetPointer() : nullptr;
}

std::string vtkMocapEditList::GetLastError()
{
  return this->Internal->LastError;
}

int vtkMocapEditList::GetNumberOfLastNotes()
{
  return static_cast<int>(this->Internal->LastReport.Notes.size());
}

std::string vtkMocapEditList::GetLastNote(int i)
{
  const auto& n = this->Internal->LastReport.Notes;
  return i >= 0 && i < static_cast<int>(n.size()) ? n[static_cast<std::size_t>(i)] : std::string();
}

int vtkMocapEditList::GetNumberOfLastSeams()
{
  return static_cast<int>(this->Internal->LastReport.Seams.size());
}

vtkIdType vtkMocapEditList::GetLastSeam(int i)
{
  const auto& s = this->Internal->LastReport.Seams;
  return i >= 0 && i < static_cast<int>(s.size())
    ? static_cast<vtkIdType>(s[static_cast<std::size_t>(i)])
    : -1;
}

void vtkMocapEditList::SetClipLoader(const ClipLoader& loader)
{
  this->Internal->Loader = loader;
}
