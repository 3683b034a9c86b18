#include "MocapTakeSplice.h"

#include "MocapGapFill.h"
#include "MocapTakeArrays.h"
#include "MocapTakeView.h"
#include "vtkMocapTake.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <set>
#include <sstream>

namespace mocap
{
namespace edit
{
namespace
{
// One contiguous run of frames of a source take that goes into the output.
struct Piece
{
  const Clip* Source = nullptr;
  long long Begin = 0;
  long long End = 0;
  bool Moved = false;
  HorizontalMove Move;
  long long Count() const { return this->End - this->Begin; }
};

std::string Seconds(double s)
{
  std::ostringstream os;
  os.precision(6);
  os << s << " s";
  return os.str();
}

vtkIdType Frames(vtkPolyData* take)
{
  return vtkMocapTake::GetNumberOfFrames(take);
}

// Analog samples per frame of a clip, 0 when it has no analog table; -1 when the table does
// not fit its take.
long long AnalogPerFrame(const Clip& c)
{
  if (!c.Analog || c.Analog->GetNumberOfColumns() == 0)
  {
    return 0;
  }
  const long long rows = c.Analog->GetNumberOfRows();
  const long long frames = Frames(c.Take);
  if (frames <= 0)
  {
    return rows == 0 ? 0 : -1;
  }
  return rows % frames == 0 ? rows / frames : -1;
}

bool IsFloating(vtkAbstractArray* a)
{
  const int t = a->GetDataType();
  return t == VTK_DOUBLE || t == VTK_FLOAT;
}

// Fill tuples [first, first + n) with NaN (floating), 0 (integers) or "" (strings).
void FillBlank(vtkAbstractArray* out, vtkIdType first, vtkIdType n)
{
  if (auto* d = vtkDataArray::SafeDownCast(out))
  {
    const double v = IsFloating(d) ? std::nan("") : 0.0;
    for (vtkIdType t = first; t < first + n; ++t)
    {
      for (int c = 0; c < d->GetNumberOfComponents(); ++c)
      {
        d->SetComponent(t, c, v);
      }
    }
  }
  else if (auto* s = vtkStringArray::SafeDownCast(out))
  {
    for (vtkIdType t = first; t < first + n; ++t)
    {
      for (int c = 0; c < s->GetNumberOfComponents(); ++c)
      {
        s->SetValue(t * s->GetNumberOfComponents() + c, "");
      }
    }
  }
}

bool Compatible(vtkAbstractArray* proto, vtkAbstractArray* src)
{
  return src && src->GetNumberOfComponents() == proto->GetNumberOfComponents() &&
    (src->GetDataType() == proto->GetDataType() ||
     (vtkDataArray::SafeDownCast(src) && vtkDataArray::SafeDownCast(proto)));
}

// Copy tuples [srcFirst, srcFirst + n) of src to out at dstFirst.
void CopyTuples(vtkAbstractArray* out, vtkIdType dstFirst, vtkIdType n, vtkIdType srcFirst,
                vtkAbstractArray* src)
{
  if (n <= 0)
  {
    return;
  }
  if (src->GetDataType() == out->GetDataType())
  {
    out->InsertTuples(dstFirst, n, srcFirst, src);
    return;
  }
  auto* d = vtkDataArray::SafeDownCast(out);
  auto* s = vtkDataArray::SafeDownCast(src);
  for (vtkIdType t = 0; t < n; ++t)
  {
    for (int c = 0; c < d->GetNumberOfComponents(); ++c)
    {
      d->SetComponent(dstFirst + t, c, s->GetComponent(srcFirst + t, c));
    }
  }
}

vtkSmartPointer<vtkAbstractArray> NewLike(vtkAbstractArray* proto, vtkIdType tuples)
{
  vtkSmartPointer<vtkAbstractArray> out;
  out.TakeReference(proto->NewInstance());
  out->SetName(proto->GetName());
  out->SetNumberOfComponents(proto->GetNumberOfComponents());
  for (int c = 0; c < proto->GetNumberOfComponents(); ++c)
  {
    if (proto->GetComponentName(c))
    {
      out->SetComponentName(c, proto->GetComponentName(c));
    }
  }
  out->SetNumberOfTuples(tuples);
  return out;
}

// A new array: the frames of each piece in turn, `perFrame` tuples a frame. `sources[i]` is
// piece i's array (null or incompatible: blank tuples, and `blank` set).
vtkSmartPointer<vtkAbstractArray> SpliceArray(vtkAbstractArray* proto,
                                              const std::vector<vtkAbstractArray*>& sources,
                                              const std::vector<Piece>& pieces, long long perFrame,
                                              long long totalFrames, bool& blank)
{
  auto out = NewLike(proto, static_cast<vtkIdType>(totalFrames * perFrame));
  vtkIdType dst = 0;
  for (std::size_t i = 0; i < pieces.size(); ++i)
  {
    const vtkIdType n = static_cast<vtkIdType>(pieces[i].Count() * perFrame);
    if (Compatible(proto, sources[i]))
    {
      CopyTuples(out, dst, n, static_cast<vtkIdType>(pieces[i].Begin * perFrame), sources[i]);
    }
    else
    {
      FillBlank(out, dst, n);
      blank = true;
    }
    dst += n;
  }
  return out;
}

bool StartsWith(const std::string& s, const char* prefix)
{
  return s.rfind(prefix, 0) == 0;
}

// --- the C3D parameter directory ------------------------------------------------------------

// Index of parameter `key` ("EVENT:TIMES") in C3D:Entries, or -1.
vtkIdType EntryIndex(vtkFieldData* fd, const std::string& key)
{
  auto* entries = vtkStringArray::SafeDownCast(fd->GetAbstractArray("C3D:Entries"));
  if (!entries)
  {
    return -1;
  }
  for (vtkIdType i = 0; i < entries->GetNumberOfValues(); ++i)
  {
    if (entries->GetValue(i) == key)
    {
      return i;
    }
  }
  return -1;
}

std::vector<int> EntryDimensions(vtkFieldData* fd, const std::string& key)
{
  std::vector<int> dims;
  auto* d = vtkStringArray::SafeDownCast(fd->GetAbstractArray("C3D:EntryDimensions"));
  const vtkIdType i = EntryIndex(fd, key);
  if (!d || i < 0 || i >= d->GetNumberOfValues())
  {
    return dims;
  }
  std::stringstream ss(d->GetValue(i));
  std::string part;
  while (std::getline(ss, part, ','))
  {
    dims.push_back(std::atoi(part.c_str()));
  }
  return dims;
}

// Replace the last dimension of parameter `key` by `last` (the directory array is copied).
void SetLastDimension(vtkFieldData* fd, const std::string& key, int last)
{
  auto* d = vtkStringArray::SafeDownCast(fd->GetAbstractArray("C3D:EntryDimensions"));
  const vtkIdType i = EntryIndex(fd, key);
  std::vector<int> dims = EntryDimensions(fd, key);
  if (!d || i < 0 || dims.empty())
  {
    return;
  }
  dims.back() = last;
  std::string text;
  for (std::size_t k = 0; k < dims.size(); ++k)
  {
    text += (k ? "," : "") + std::to_string(dims[k]);
  }
  vtkNew<vtkStringArray> copy;
  copy->DeepCopy(d);
  copy->SetName(d->GetName());
  copy->SetValue(i, text);
  fd->AddArray(copy);
}

// Set the numeric C3D parameter array `name` to `values` (same type, a new array).
void SetParameterValues(vtkFieldData* fd, const char* name, const std::vector<double>& values)
{
  auto* a = vtkDataArray::SafeDownCast(fd->GetAbstractArray(name));
  if (!a)
  {
    return;
  }
  auto copy = vtkSmartPointer<vtkDataArray>::Take(a->NewInstance());
  copy->SetName(a->GetName());
  copy->SetNumberOfComponents(1);
  copy->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
  for (std::size_t k = 0; k < values.size(); ++k)
  {
    copy->SetTuple1(static_cast<vtkIdType>(k), values[k]);
  }
  fd->AddArray(copy);
}

// A C3D int16 word: counts above 32767 are stored as their 16-bit pattern.
double Int16Word(unsigned long long v)
{
  return static_cast<double>(static_cast<std::int16_t>(static_cast<std::uint16_t>(v & 0xffff)));
}

// POINT:FRAMES and TRIAL:ACTUAL_START_FIELD / ACTUAL_END_FIELD of a take's C3D parameters.
void UpdateC3DFrameCounts(vtkPolyData* take)
{
  vtkFieldData* fd = take->GetFieldData();
  if (!fd->GetAbstractArray("C3D:Entries"))
  {
    return;
  }
  const long long frames = Frames(take);
  if (auto* a = vtkDataArray::SafeDownCast(fd->GetAbstractArray("C3D:POINT:FRAMES")))
  {
    const bool isFloat = a->GetDataType() == VTK_FLOAT;
    SetParameterValues(fd, "C3D:POINT:FRAMES",
                       { isFloat ? static_cast<double>(frames)
                                 : Int16Word(static_cast<unsigned long long>(frames)) });
  }
  // Cortex and QTM also store the count as POINT:LONG_FRAMES, which readers prefer.
  if (auto* a = vtkDataArray::SafeDownCast(fd->GetAbstractArray("C3D:POINT:LONG_FRAMES")))
  {
    const bool isFloat = a->GetDataType() == VTK_FLOAT;
    SetParameterValues(fd, "C3D:POINT:LONG_FRAMES",
                       { isFloat ? static_cast<double>(frames)
                                 : Int16Word(static_cast<unsigned long long>(frames)) });
  }
  const double rate = vtkMocapTake::GetFrameRate(take);
  const long long first = std::max(1LL, std::llround(vtkMocapTake::GetStartTime(take) * rate) + 1);
  const long long last = frames > 0 ? first + frames - 1 : first;
  auto words = [](long long v)
  {
    const auto u = static_cast<unsigned long long>(v);
    return std::vector<double>{ Int16Word(u), Int16Word(u >> 16) };
  };
  if (fd->GetAbstractArray("C3D:TRIAL:ACTUAL_START_FIELD"))
  {
    SetParameterValues(fd, "C3D:TRIAL:ACTUAL_START_FIELD", words(first));
  }
  if (fd->GetAbstractArray("C3D:TRIAL:ACTUAL_END_FIELD"))
  {
    SetParameterValues(fd, "C3D:TRIAL:ACTUAL_END_FIELD", words(last));
  }
}

// --- events ---------------------------------------------------------------------------------

// A list of events in field data: a times array and companion arrays with the same number of
// events (one or more values each).
struct EventListKind
{
  const char* Times;
  bool MinutesSeconds; // C3D EVENT:TIMES: 2 values per event, minutes then seconds
};

const EventListKind EventLists[] = {
  { "EventTimes", false },
  { "C3D:HeaderEventTimes", false },
  { "C3D:EVENT:TIMES", true },
};

long long EventCount(vtkFieldData* fd, const EventListKind& kind)
{
  auto* t = vtkDataArray::SafeDownCast(fd->GetAbstractArray(kind.Times));
  if (!t)
  {
    return -1;
  }
  long long n = t->GetNumberOfValues();
  if (kind.MinutesSeconds)
  {
    n /= 2;
    if (auto* used = vtkDataArray::SafeDownCast(fd->GetAbstractArray("C3D:EVENT:USED")))
    {
      if (used->GetNumberOfValues() > 0)
      {
        n = std::min<long long>(n, std::max(0.0, used->GetTuple1(0)));
      }
    }
  }
  return n;
}

double EventTime(vtkFieldData* fd, const EventListKind& kind, long long k)
{
  auto* t = vtkDataArray::SafeDownCast(fd->GetAbstractArray(kind.Times));
  if (kind.MinutesSeconds)
  {
    return t->GetTuple1(2 * k) * 60.0 + t->GetTuple1(2 * k + 1);
  }
  return t->GetTuple1(k);
}

// Companion arrays of a list in `fd` with `n` events: their names.
std::vector<std::string> EventCompanions(vtkFieldData* fd, const EventListKind& kind, long long n)
{
  std::vector<std::string> names;
  const std::string times = kind.Times;
  for (int i = 0; i < fd->GetNumberOfArrays(); ++i)
  {
    vtkAbstractArray* a = fd->GetAbstractArray(i);
    if (!a || !a->GetName() || times == a->GetName())
    {
      continue;
    }
    const std::string name = a->GetName();
    bool member = false;
    if (times == "EventTimes")
    {
      member = StartsWith(name, "Event") && a->GetNumberOfTuples() == n;
    }
    else if (times == "C3D:HeaderEventTimes")
    {
      member = name == "C3D:HeaderEventLabels" || name == "C3D:HeaderEventDisplay";
    }
    else if (StartsWith(name, "C3D:EVENT:") && name != "C3D:EVENT:USED" && n > 0)
    {
      const auto dims = EntryDimensions(fd, name.substr(4));
      member = !dims.empty() && dims.back() == n && a->GetNumberOfTuples() % n == 0;
    }
    if (member)
    {
      names.push_back(name);
    }
  }
  return names;
}

struct OutputEvent
{
  const Clip* Source;
  long long Index;
  double Time;
};

// Move the events of every list with the pieces; note those of `destination` that were cut.
void SpliceEvents(vtkFieldData* outFd, const Clip& destination, const std::vector<Piece>& pieces,
                  double outStart, double rate, EditReport& report)
{
  std::vector<long long> outBegin;
  long long acc = 0;
  for (const Piece& p : pieces)
  {
    outBegin.push_back(acc);
    acc += p.Count();
  }
  for (const EventListKind& kind : EventLists)
  {
    // The list's prototype arrays come from the first take that has it.
    vtkFieldData* protoFd = nullptr;
    std::vector<const Clip*> sources{ &destination };
    for (const Piece& p : pieces)
    {
      sources.push_back(p.Source);
    }
    for (const Clip* c : sources)
    {
      if (EventCount(c->Take->GetFieldData(), kind) >= 0)
      {
        protoFd = c->Take->GetFieldData();
        break;
      }
    }
    if (!protoFd)
    {
      continue;
    }
    const std::vector<std::string> companions =
      EventCompanions(protoFd, kind, EventCount(protoFd, kind));

    std::vector<OutputEvent> kept;
    std::set<std::pair<const Clip*, long long>> placed;
    for (std::size_t i = 0; i < pieces.size(); ++i)
    {
      const Piece& p = pieces[i];
      vtkPolyData* src = p.Source->Take;
      vtkFieldData* fd = src->GetFieldData();
      const long long n = EventCount(fd, kind);
      const double srcStart = vtkMocapTake::GetStartTime(src);
      const double srcRate = vtkMocapTake::GetFrameRate(src);
      const long long srcFrames = Frames(src);
      const double shift = outStart + outBegin[i] / rate - (srcStart + p.Begin / srcRate);
      for (long long k = 0; k < n; ++k)
      {
        const double t = EventTime(fd, kind, k);
        const long long f = std::llround((t - srcStart) * srcRate);
        const bool inside = (f >= p.Begin || p.Begin == 0) && (f < p.End || p.End == srcFrames);
        if (inside && placed.insert({ p.Source, k }).second)
        {
          kept.push_back({ p.Source, k, t + shift });
        }
      }
    }
    // Notes for events of the destination that no piece kept (only the main list).
    if (std::string(kind.Times) == "EventTimes")
    {
      vtkFieldData* fd = destination.Take->GetFieldData();
      auto* labels = vtkStringArray::SafeDownCast(fd->GetAbstractArray("EventLabels"));
      const long long n = EventCount(fd, kind);
      std::string dropped;
      long long count = 0;
      for (long long k = 0; k < n; ++k)
      {
        bool fromDestination = false;
        for (const Piece& p : pieces)
        {
          fromDestination = fromDestination || p.Source == &destination;
        }
        if (fromDestination && !placed.count({ &destination, k }))
        {
          ++count;
          dropped += std::string(count > 1 ? ", " : "") +
            (labels && k < labels->GetNumberOfValues() && !labels->GetValue(k).empty()
               ? labels->GetValue(k)
               : std::string("an unnamed event")) +
            " at " + Seconds(EventTime(fd, kind, k));
        }
      }
      if (count > 0)
      {
        report.Notes.push_back(std::to_string(count) + " event" + (count > 1 ? "s" : "") +
                               " dropped with the frames cut: " + dropped);
      }
    }

    // The new times array.
    auto* protoTimes = protoFd->GetAbstractArray(kind.Times);
    const long long m = static_cast<long long>(kept.size());
    auto times = NewLike(protoTimes, static_cast<vtkIdType>(kind.MinutesSeconds ? 2 * m : m));
    auto* t = vtkDataArray::SafeDownCast(times);
    for (long long e = 0; e < m; ++e)
    {
      const double v = kept[e].Time;
      if (kind.MinutesSeconds)
      {
        const double minutes = std::floor(v / 60.0);
        t->SetTuple1(2 * e, minutes);
        t->SetTuple1(2 * e + 1, v - 60.0 * minutes);
      }
      else
      {
        t->SetTuple1(e, v);
      }
    }
    outFd->AddArray(times);
    if (kind.MinutesSeconds)
    {
      SetLastDimension(outFd, "EVENT:TIMES", static_cast<int>(m));
      SetParameterValues(outFd, "C3D:EVENT:USED", { static_cast<double>(m) });
    }
    // Companions: each event's tuples copied from its own take.
    const long long protoN = std::max(1LL, EventCount(protoFd, kind));
    for (const std::string& name : companions)
    {
      vtkAbstractArray* proto = protoFd->GetAbstractArray(name.c_str());
      const vtkIdType width = proto->GetNumberOfTuples() / protoN;
      auto out = NewLike(proto, width * m);
      for (long long e = 0; e < m; ++e)
      {
        vtkAbstractArray* src =
          kept[e].Source->Take->GetFieldData()->GetAbstractArray(name.c_str());
        const vtkIdType first = static_cast<vtkIdType>(kept[e].Index * width);
        if (Compatible(proto, src) && first + width <= src->GetNumberOfTuples())
        {
          CopyTuples(out, static_cast<vtkIdType>(e * width), width, first, src);
        }
        else
        {
          FillBlank(out, static_cast<vtkIdType>(e * width), width);
        }
      }
      outFd->AddArray(out);
      if (StartsWith(name, "C3D:EVENT:"))
      {
        SetLastDimension(outFd, name.substr(4), static_cast<int>(m));
      }
    }
  }
}

bool IsEventArray(vtkFieldData* fd, const std::string& name)
{
  return StartsWith(name, "Event") || StartsWith(name, "C3D:HeaderEvent") ||
    (StartsWith(name, "C3D:EVENT:") && fd);
}

// --- roots and alignment --------------------------------------------------------------------

// The skeleton's root (the first joint without a parent that has a child); -1 for a take of
// independent markers, whose "root" is the centroid of the markers present.
int RootJoint(const TakeView& v)
{
  const auto& parents = v.Parents();
  for (int j = 0; j < v.Joints(); ++j)
  {
    if (parents[j] < 0 && std::find(parents.begin(), parents.end(), j) != parents.end())
    {
      return j;
    }
  }
  return -1;
}

bool RootAt(const TakeView& v, int root, long long f, Eigen::Vector3d& p, double& heading,
            bool& hasHeading, const Eigen::Vector3d& up)
{
  hasHeading = false;
  if (root >= 0)
  {
    if (v.Valid(f, root) == mocap::Missing)
    {
      return false;
    }
    p = v.Position(f, root);
    if (v.HasOrientation())
    {
      heading = Heading(v.Orientation(f, root), up);
      hasHeading = true;
    }
    return p.allFinite();
  }
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int n = 0;
  for (int j = 0; j < v.Joints(); ++j)
  {
    if (v.Valid(f, j) != mocap::Missing && v.Position(f, j).allFinite())
    {
      sum += v.Position(f, j);
      ++n;
    }
  }
  if (n == 0)
  {
    return false;
  }
  p = sum / n;
  return true;
}

// The move that makes take `fv` from frame `ff` on continue from frame `lf` of take `lv`
// (itself moved by `leader`): the follower's root at `ff` lands on the leader's root at `lf`
// plus the follower's own horizontal step into `ff`, and its heading continues the leader's.
bool Continue(const TakeView& lv, long long lf, const HorizontalMove& leader, const TakeView& fv,
              long long ff, const Eigen::Vector3d& up, HorizontalMove& move)
{
  const int lroot = RootJoint(lv), froot = RootJoint(fv);
  Eigen::Vector3d l, f, a, b;
  double lh = 0, fh = 0, ignored = 0;
  bool hl = false, hf = false, h = false;
  if (!RootAt(lv, lroot, lf, l, lh, hl, up) || !RootAt(fv, froot, ff, f, fh, hf, up))
  {
    return false;
  }
  Eigen::Vector3d step = Eigen::Vector3d::Zero();
  if (ff > 0 && RootAt(fv, froot, ff - 1, a, ignored, h, up))
  {
    step = f - a;
  }
  else if (ff + 1 < fv.Frames() && RootAt(fv, froot, ff + 1, b, ignored, h, up))
  {
    step = b - f;
  }
  step -= step.dot(up) * up;
  const bool turn = hl && hf;
  const double toHeading = lh + leader.Turn;
  const double turnAngle = turn ? toHeading - fh : 0.0;
  const Eigen::Vector3d target =
    leader.Apply(l) + Eigen::Quaterniond(Eigen::AngleAxisd(turnAngle, up)) * step;
  move = MatchRoot(f, fh, target, fh + turnAngle, up, turn);
  return true;
}

// Apply the pieces' moves to the output's positions and orientations.
void ApplyMoves(vtkPolyData* out, const std::vector<Piece>& pieces)
{
  TakeView v;
  std::string error;
  if (!v.Bind(out, error))
  {
    return;
  }
  long long f0 = 0;
  for (const Piece& p : pieces)
  {
    if (p.Moved && !p.Move.IsIdentity())
    {
      for (long long f = f0; f < f0 + p.Count(); ++f)
      {
        for (int j = 0; j < v.Joints(); ++j)
        {
          auto pos = v.Position(f, j);
          pos = p.Move.Apply(Eigen::Vector3d(pos));
          if (v.HasOrientation())
          {
            Eigen::Quaterniond q = (p.Move.Rotation * v.Orientation(f, j)).normalized();
            if (q.w() < 0)
            {
              q.coeffs() = -q.coeffs();
            }
            v.SetOrientation(f, j, q);
          }
        }
      }
    }
    f0 += p.Count();
  }
}

// --- the splice -----------------------------------------------------------------------------

bool Splice(const Clip& destination, const std::vector<Piece>& pieces, double outStart,
            Clip& result, EditReport& report, std::string& error)
{
  vtkPolyData* meta = destination.Take;
  const int J = vtkMocapTake::GetNumberOfJoints(meta);
  const double rate = vtkMocapTake::GetFrameRate(meta);
  long long total = 0;
  for (const Piece& p : pieces)
  {
    total += p.Count();
  }
  if (total <= 0)
  {
    error = "the edit leaves no frames";
    return false;
  }
  auto out = vtkSmartPointer<vtkPolyData>::New();

  // Points.
  {
    std::vector<vtkAbstractArray*> sources;
    for (const Piece& p : pieces)
    {
      sources.push_back(p.Source->Take->GetPoints()->GetData());
    }
    bool blank = false;
    auto data = SpliceArray(meta->GetPoints()->GetData(), sources, pieces, J, total, blank);
    vtkNew<vtkPoints> points;
    points->SetData(vtkDataArray::SafeDownCast(data));
    out->SetPoints(points);
  }
  // Point data: every array of the destination, frame blocks of J tuples.
  vtkPointData* pd = meta->GetPointData();
  for (int i = 0; i < pd->GetNumberOfArrays(); ++i)
  {
    vtkAbstractArray* proto = pd->GetAbstractArray(i);
    if (!proto || !proto->GetName())
    {
      continue;
    }
    std::vector<vtkAbstractArray*> sources;
    for (const Piece& p : pieces)
    {
      vtkAbstractArray* s = p.Source->Take->GetPointData()->GetAbstractArray(proto->GetName());
      if (!s && std::strcmp(proto->GetName(), mocap::arrays::Orientation) == 0)
      {
        error = "the clip has no orientations, the take has";
        return false;
      }
      sources.push_back(s);
    }
    bool blank = false;
    auto data = SpliceArray(proto, sources, pieces, J, total, blank);
    if (blank)
    {
      report.Notes.push_back(std::string("point data '") + proto->GetName() +
                             "' is missing in a clip: blank there");
    }
    out->GetPointData()->AddArray(data);
  }
  // Field data: per-frame arrays spliced, event lists rebuilt, the rest shared.
  vtkFieldData* fd = meta->GetFieldData();
  vtkFieldData* outFd = out->GetFieldData();
  const long long metaFrames = Frames(meta);
  for (int i = 0; i < fd->GetNumberOfArrays(); ++i)
  {
    vtkAbstractArray* a = fd->GetAbstractArray(i);
    if (!a || !a->GetName())
    {
      continue;
    }
    const std::string name = a->GetName();
    if (IsPerFrameFieldArray(name, a->GetNumberOfTuples(), metaFrames))
    {
      std::vector<vtkAbstractArray*> sources;
      for (const Piece& p : pieces)
      {
        vtkAbstractArray* s = p.Source->Take->GetFieldData()->GetAbstractArray(name.c_str());
        sources.push_back(s && s->GetNumberOfTuples() == Frames(p.Source->Take) ? s : nullptr);
      }
      bool blank = false;
      outFd->AddArray(SpliceArray(a, sources, pieces, 1, total, blank));
      if (blank)
      {
        report.Notes.push_back("per-frame field data '" + name +
                               "' is missing in a clip: " + "blank there");
      }
    }
    else
    {
      outFd->AddArray(a);
    }
  }
  // Frame numbers and times as a file wrote them (TRC) stay true only for one run of frames.
  if (pieces.size() > 1)
  {
    outFd->RemoveArray("FrameNumbers");
    outFd->RemoveArray("FrameTimes");
  }
  // TRC blank samples (f*J + j) follow their frames.
  if (auto* blank = vtkDataArray::SafeDownCast(fd->GetAbstractArray("TRC:BlankSamples")))
  {
    auto moved = vtkSmartPointer<vtkDataArray>::Take(blank->NewInstance());
    moved->SetName(blank->GetName());
    long long f0 = 0;
    for (const Piece& p : pieces)
    {
      for (vtkIdType i = 0; p.Source == &destination && i < blank->GetNumberOfTuples(); ++i)
      {
        const long long s = static_cast<long long>(blank->GetTuple1(i));
        const long long f = s / std::max(1, J);
        if (f >= p.Begin && f < p.End)
        {
          moved->InsertNextTuple1(static_cast<double>((f - p.Begin + f0) * J + s % J));
        }
      }
      f0 += p.Count();
    }
    outFd->AddArray(moved);
  }
  vtkMocapTake::SetStartTime(out, outStart);
  SpliceEvents(outFd, destination, pieces, outStart, rate, report);
  UpdateC3DFrameCounts(out);
  ApplyMoves(out, pieces);

  // Analog channels, at their own rate: S samples a frame.
  const Clip* analogProto = destination.Analog ? &destination : nullptr;
  for (const Piece& p : pieces)
  {
    if (!analogProto && p.Source->Analog && p.Source->Analog->GetNumberOfColumns() > 0)
    {
      analogProto = p.Source;
    }
  }
  vtkSmartPointer<vtkTable> analog;
  if (analogProto && analogProto->Analog->GetNumberOfColumns() > 0)
  {
    const long long S = AnalogPerFrame(*analogProto);
    vtkTable* proto = analogProto->Analog;
    if (S < 0)
    {
      error = "the analog table has " + std::to_string(proto->GetNumberOfRows()) +
        " rows, not a whole number of samples for each of the take's " +
        std::to_string(Frames(analogProto->Take)) + " frames";
      return false;
    }
    analog = vtkSmartPointer<vtkTable>::New();
    bool missing = false;
    for (const Piece& p : pieces)
    {
      const Clip* c = p.Source;
      if (!c->Analog || c->Analog->GetNumberOfColumns() == 0)
      {
        missing = true;
        continue;
      }
      if (AnalogPerFrame(*c) != S || c->Analog->GetNumberOfColumns() != proto->GetNumberOfColumns())
      {
        error = "the analog channels differ: " + std::to_string(proto->GetNumberOfColumns() - 1) +
          " channels at " + std::to_string(S) + " samples a frame against " +
          std::to_string(c->Analog->GetNumberOfColumns() - 1) + " at " +
          std::to_string(AnalogPerFrame(*c));
        return false;
      }
      for (vtkIdType col = 0; col < proto->GetNumberOfColumns(); ++col)
      {
        const char* a = proto->GetColumnName(col);
        const char* b = c->Analog->GetColumnName(col);
        if ((a ? a : std::string()) != (b ? b : std::string()))
        {
          error = std::string("the analog channels differ: channel ") + std::to_string(col) +
            " is '" + (a ? a : "") + "' in one take and '" + (b ? b : "") + "' in the other";
          return false;
        }
      }
    }
    if (missing)
    {
      report.Notes.push_back("a clip has no analog channels: they are blank (NaN) there");
    }
    const double analogRate = static_cast<double>(S) * rate;
    for (vtkIdType col = 0; col < proto->GetNumberOfColumns(); ++col)
    {
      vtkAbstractArray* column = proto->GetColumn(col);
      const char* colName = proto->GetColumnName(col);
      if (col == 0 && colName && std::string(colName) == "Time")
      {
        vtkNew<vtkDoubleArray> time;
        time->SetName("Time");
        time->SetNumberOfValues(static_cast<vtkIdType>(total * S));
        for (vtkIdType r = 0; r < time->GetNumberOfValues(); ++r)
        {
          time->SetValue(r, outStart + static_cast<double>(r) / analogRate);
        }
        analog->AddColumn(time);
        continue;
      }
      std::vector<vtkAbstractArray*> sources;
      for (const Piece& p : pieces)
      {
        sources.push_back(p.Source->Analog ? p.Source->Analog->GetColumn(col) : nullptr);
      }
      bool blank = false;
      analog->AddColumn(SpliceArray(column, sources, pieces, S, total, blank));
    }
    vtkFieldData* tfd = proto->GetFieldData();
    for (int i = 0; i < tfd->GetNumberOfArrays(); ++i)
    {
      analog->GetFieldData()->AddArray(tfd->GetAbstractArray(i));
    }
  }
  result.Take = out;
  result.Analog = analog;
  std::string check = vtkMocapTake::Validate(out);
  if (!check.empty())
  {
    error = "the edited take is not sound: " + check;
    return false;
  }
  return true;
}

bool BindClip(const Clip& c, TakeView& view, const char* what, std::string& error)
{
  if (!c.Take)
  {
    error = std::string("no ") + what;
    return false;
  }
  std::string why;
  if (!view.Bind(c.Take, why))
  {
    error = std::string("the ") + what + " is not a take: " + why;
    return false;
  }
  return true;
}

std::string RangeText(const FrameRange& r, const TakeView& v)
{
  return "frames " + std::to_string(r.Begin) + ":" + std::to_string(r.End) + " (" +
    Seconds(v.FrameTime(r.Begin)) + " to " + Seconds(v.FrameTime(r.End)) + ")";
}

bool BlendSeams(Clip& out, const EditSettings& settings, EditReport& report, std::string& error)
{
  const long long F = Frames(out.Take);
  for (long long s : report.Seams)
  {
    const FrameRange w = SeamWindow(s, settings.BlendFrames, F);
    if (w.Count() > 0 && !BlendSeam(out.Take, w, error))
    {
      return false;
    }
  }
  return true;
}
} // namespace

bool IsPerFrameFieldArray(const std::string& name, long long tuples, long long frames)
{
  static const std::set<std::string> perJoint = { mocap::arrays::JointNames,
                                                  mocap::arrays::JointParents,
                                                  "BVH:Offsets",
                                                  "BVH:Channels",
                                                  "BVH:EndSite",
                                                  HistoryArray };
  return frames > 1 && tuples == frames && !perJoint.count(name) && !StartsWith(name, "Event") &&
    !StartsWith(name, "C3D:");
}

std::string CompareSkeletons(vtkPolyData* a, vtkPolyData* b)
{
  const int na = vtkMocapTake::GetNumberOfJoints(a), nb = vtkMocapTake::GetNumberOfJoints(b);
  std::vector<std::string> ja, jb;
  for (int j = 0; j < na; ++j)
  {
    ja.push_back(vtkMocapTake::GetJointName(a, j));
  }
  for (int j = 0; j < nb; ++j)
  {
    jb.push_back(vtkMocapTake::GetJointName(b, j));
  }
  auto list = [](const std::vector<std::string>& names)
  {
    std::string s;
    const std::size_t shown = std::min<std::size_t>(names.size(), 8);
    for (std::size_t k = 0; k < shown; ++k)
    {
      s += (k ? ", " : "") + names[k];
    }
    if (names.size() > shown)
    {
      s += " and " + std::to_string(names.size() - shown) + " more";
    }
    return s;
  };
  std::vector<std::string> onlyA, onlyB;
  const std::set<std::string> sa(ja.begin(), ja.end()), sb(jb.begin(), jb.end());
  for (const auto& n : ja)
  {
    if (!sb.count(n))
    {
      onlyA.push_back(n);
    }
  }
  for (const auto& n : jb)
  {
    if (!sa.count(n))
    {
      onlyB.push_back(n);
    }
  }
  if (!onlyA.empty() || !onlyB.empty())
  {
    std::string s =
      "the takes have different joints (" + std::to_string(na) + " and " + std::to_string(nb) + ")";
    if (!onlyA.empty())
    {
      s += "; only in the destination: " + list(onlyA);
    }
    if (!onlyB.empty())
    {
      s += "; only in the clip: " + list(onlyB);
    }
    return s;
  }
  if (na != nb)
  {
    return "the takes have different joint counts (" + std::to_string(na) + " and " +
      std::to_string(nb) + ") with repeated names";
  }
  for (int j = 0; j < na; ++j)
  {
    if (ja[j] != jb[j])
    {
      return "the takes have the same joints in another order: joint " + std::to_string(j) +
        " is " + ja[j] + " in the destination and " + jb[j] + " in the clip";
    }
    if (vtkMocapTake::GetJointParent(a, j) != vtkMocapTake::GetJointParent(b, j))
    {
      return "joint " + ja[j] + " has another parent in the clip";
    }
  }
  if (vtkMocapTake::HasOrientation(a) != vtkMocapTake::HasOrientation(b))
  {
    return vtkMocapTake::HasOrientation(a) ? "the destination has orientations, the clip has not"
                                           : "the clip has orientations, the destination has not";
  }
  return std::string();
}

void AppendHistory(vtkPolyData* take, const std::string& line)
{
  vtkFieldData* fd = take->GetFieldData();
  vtkNew<vtkStringArray> history;
  history->SetName(HistoryArray);
  if (auto* old = vtkStringArray::SafeDownCast(fd->GetAbstractArray(HistoryArray)))
  {
    for (vtkIdType i = 0; i < old->GetNumberOfValues(); ++i)
    {
      history->InsertNextValue(old->GetValue(i));
    }
  }
  history->InsertNextValue(line);
  fd->AddArray(history);
}

std::vector<std::string> History(vtkPolyData* take)
{
  std::vector<std::string> lines;
  if (auto* h = vtkStringArray::SafeDownCast(take->GetFieldData()->GetAbstractArray(HistoryArray)))
  {
    for (vtkIdType i = 0; i < h->GetNumberOfValues(); ++i)
    {
      lines.push_back(h->GetValue(i));
    }
  }
  return lines;
}

bool BlendSeam(vtkPolyData* take, const FrameRange& window, std::string& error)
{
  TakeView v;
  if (!v.Bind(take, error))
  {
    return false;
  }
  // The project's gap filler (Filters/Interpolation) in its frame-range mode, linear with
  // slerp. Its Bezier (alpha auto) and its segment-length restoration made the measured seams
  // of 01_01 jump more than the take's own 99th-percentile step (Documentation/Editing.md).
  mocap::interp::TakeArrays arrays;
  arrays.Frames = v.Frames();
  arrays.Joints = v.Joints();
  arrays.Positions = v.Positions().data();
  arrays.Orientations = v.OrientationWXYZ();
  arrays.Valid = v.Valid();
  arrays.Parents = v.Parents();
  mocap::interp::Settings settings;
  settings.FillMethod = mocap::interp::Method::Linear;
  settings.RestoreLengths = false;
  settings.CorrectOrientations = false;
  settings.RangeFirst = window.Begin;
  settings.RangeLast = window.End - 1;
  settings.Threads = 1;
  mocap::interp::Result result;
  if (!mocap::interp::FillGaps(arrays, settings, result, error))
  {
    error = "the seam at frames " + std::to_string(window.Begin) + ":" +
      std::to_string(window.End) + " could not be filled: " + error;
    return false;
  }
  take->GetPoints()->Modified();
  return true;
}

bool ExtractFrames(const Clip& in, const FrameRange& range, Clip& out, EditReport& report,
                   std::string& error)
{
  TakeView v;
  if (!BindClip(in, v, "take", error))
  {
    return false;
  }
  if (range.Begin < 0 || range.End > v.Frames() || range.Begin >= range.End)
  {
    error = "frames " + std::to_string(range.Begin) + ":" + std::to_string(range.End) +
      " are not a range of the take's " + std::to_string(v.Frames()) + " frames";
    return false;
  }
  std::vector<Piece> pieces{ { &in, range.Begin, range.End } };
  if (!Splice(in, pieces, v.FrameTime(range.Begin), out, report, error))
  {
    return false;
  }
  AppendHistory(out.Take,
                "extract " + RangeText(range, v) + " of " + std::to_string(v.Frames()) + " frames");
  return true;
}

bool RemoveFrames(const Clip& in, const FrameRange& range, const EditSettings& settings, Clip& out,
                  EditReport& report, std::string& error)
{
  TakeView v;
  if (!BindClip(in, v, "take", error))
  {
    return false;
  }
  if (range.Begin < 0 || range.End > v.Frames() || range.Begin >= range.End)
  {
    error = "frames " + std::to_string(range.Begin) + ":" + std::to_string(range.End) +
      " are not a range of the take's " + std::to_string(v.Frames()) + " frames";
    return false;
  }
  if (range.Begin == 0 && range.End == v.Frames())
  {
    error = "removing " + RangeText(range, v) + " would leave no frames";
    return false;
  }
  std::vector<Piece> pieces;
  if (range.Begin > 0)
  {
    pieces.push_back({ &in, 0, range.Begin });
  }
  if (range.End < v.Frames())
  {
    pieces.push_back({ &in, range.End, v.Frames() });
  }
  bool aligned = false;
  if (settings.Align && pieces.size() == 2)
  {
    // The frames after the cut continue from the root's position and heading before it.
    const Eigen::Vector3d up = UpVector(vtkMocapTake::GetUpAxis(in.Take));
    aligned = pieces[1].Moved =
      Continue(v, range.Begin - 1, HorizontalMove(), v, range.End, up, pieces[1].Move);
  }
  const double start = range.Begin == 0 ? v.FrameTime(range.End) : v.StartTime();
  if (!Splice(in, pieces, start, out, report, error))
  {
    return false;
  }
  if (pieces.size() == 2)
  {
    report.Seams.push_back(range.Begin);
  }
  if (!BlendSeams(out, settings, report, error))
  {
    return false;
  }
  AppendHistory(out.Take,
                "remove " + RangeText(range, v) + " of " + std::to_string(v.Frames()) +
                  " frames; blend " + std::to_string(settings.BlendFrames) +
                  " frames each side of the seam" +
                  (aligned ? "; the frames after it moved to continue the root's path" : ""));
  return true;
}

bool InsertTake(const Clip& destination, const Clip& clipIn, long long at,
                const EditSettings& settings, Clip& out, EditReport& report, std::string& error)
{
  TakeView dv, cv;
  if (!BindClip(destination, dv, "take", error) || !BindClip(clipIn, cv, "clip", error))
  {
    return false;
  }
  if (at < 0 || at > dv.Frames())
  {
    error = "frame " + std::to_string(at) + " is outside the take's " +
      std::to_string(dv.Frames()) + " frames (0 to " + std::to_string(dv.Frames()) + ")";
    return false;
  }
  const std::string differ = CompareSkeletons(destination.Take, clipIn.Take);
  if (!differ.empty())
  {
    error = "cannot join: " + differ;
    return false;
  }
  Clip clip = clipIn;
  if (std::fabs(cv.FrameRate() - dv.FrameRate()) > 1e-9 * dv.FrameRate())
  {
    EditReport ignored;
    if (!ResampleTake(clipIn, dv.FrameRate(), clip, ignored, error))
    {
      return false;
    }
    report.Notes.push_back("the clip (" + std::to_string(cv.FrameRate()) +
                           " Hz) was resampled to the take's " + std::to_string(dv.FrameRate()) +
                           " Hz");
    if (!BindClip(clip, cv, "clip", error))
    {
      return false;
    }
  }
  const long long F = dv.Frames(), C = cv.Frames();
  Piece head{ &destination, 0, at };
  Piece middle{ &clip, 0, C };
  Piece tail{ &destination, at, F };
  std::string alignNote;
  if (settings.Align)
  {
    const Eigen::Vector3d up = UpVector(vtkMocapTake::GetUpAxis(destination.Take));
    bool ok = false;
    if (at > 0)
    {
      // The clip continues from frame at - 1; the rest of the take continues from the clip.
      ok = Continue(dv, at - 1, HorizontalMove(), cv, 0, up, middle.Move);
      if (ok && at < F)
      {
        tail.Moved = Continue(cv, C - 1, middle.Move, dv, at, up, tail.Move);
      }
    }
    else
    {
      // Pasted first: the take stays, the clip is placed so that the take continues from it.
      HorizontalMove follow;
      ok = Continue(cv, C - 1, HorizontalMove(), dv, 0, up, follow);
      middle.Move = Inverse(follow);
    }
    middle.Moved = ok;
    if (ok)
    {
      alignNote = "; clip aligned to the take's root" +
        std::string(tail.Moved ? " and the rest moved to follow it" : "");
    }
    else
    {
      report.Notes.push_back("the root is missing where the clip joins: not aligned");
    }
  }
  std::vector<Piece> pieces;
  for (const Piece& p : { head, middle, tail })
  {
    if (p.Count() > 0)
    {
      pieces.push_back(p);
    }
  }
  if (!Splice(destination, pieces, dv.StartTime(), out, report, error))
  {
    return false;
  }
  if (at > 0)
  {
    report.Seams.push_back(at);
  }
  if (at < F)
  {
    report.Seams.push_back(at + C);
  }
  if (!BlendSeams(out, settings, report, error))
  {
    return false;
  }
  AppendHistory(out.Take,
                "insert a clip of " + std::to_string(C) + " frames at frame " + std::to_string(at) +
                  " (" + Seconds(dv.FrameTime(at)) + ") of " + std::to_string(F) +
                  " frames; blend " + std::to_string(settings.BlendFrames) + " frames each side" +
                  alignNote);
  return true;
}

bool ResampleTake(const Clip& in, double rate, Clip& out, EditReport& report, std::string& error)
{
  TakeView v;
  if (!BindClip(in, v, "take", error))
  {
    return false;
  }
  if (!(rate > 0) || !std::isfinite(rate) || rate > 1e6)
  {
    error = "frame rate " + std::to_string(rate) + " is not a positive rate (Hz)";
    return false;
  }
  const long long F = v.Frames();
  const int J = v.Joints();
  const long long G = ResampledCount(F, v.FrameRate(), rate);
  if (G > (1LL << 31) / std::max(1, J))
  {
    error = "resampling to " + std::to_string(rate) + " Hz would give too many frames";
    return false;
  }
  const auto places = ResamplePlaces(F, v.FrameRate(), G, rate);
  vtkNew<vtkPolyData> take;
  if (!vtkMocapTake::Initialize(take, G, J, v.HasOrientation(), false))
  {
    error = "cannot allocate the resampled take";
    return false;
  }
  TakeView w;
  std::string why;
  // Joints, rate and start first, so the view binds.
  for (int j = 0; j < J; ++j)
  {
    vtkMocapTake::SetJoint(take, j, v.JointNames()[j], v.Parents()[j]);
  }
  vtkMocapTake::SetFrameRate(take, rate);
  if (!w.Bind(take, why))
  {
    error = why;
    return false;
  }
  std::vector<double> track(static_cast<std::size_t>(3 * F)), result(3 * places.size());
  std::vector<std::uint8_t> valid(static_cast<std::size_t>(F)), outValid(places.size());
  for (int j = 0; j < J; ++j)
  {
    for (long long f = 0; f < F; ++f)
    {
      Eigen::Map<Eigen::Vector3d>(track.data() + 3 * f) = v.Position(f, j);
      valid[f] = v.Valid(f, j);
    }
    ResampleCubic(track.data(), 3, F, places, result.data(), valid.data(), 1, outValid.data());
    for (long long g = 0; g < G; ++g)
    {
      w.Position(g, j) = Eigen::Map<Eigen::Vector3d>(result.data() + 3 * g);
      w.Valid()[w.Index(g, j)] = outValid[g];
      if (v.HasOrientation())
      {
        const SamplePlace& p = places[g];
        Eigen::Quaterniond q = v.Orientation(p.Index, j);
        if (p.Fraction > 0 && p.Index + 1 < F)
        {
          q = Slerp(q, v.Orientation(p.Index + 1, j), p.Fraction);
          if (q.w() < 0)
          {
            q.coeffs() = -q.coeffs();
          }
        }
        w.SetOrientation(g, j, q);
      }
    }
  }
  // Other point data and per-frame field data: the nearest frame.
  auto nearest = [&](long long g)
  {
    const SamplePlace& p = places[g];
    return (p.Fraction > 0.5 && p.Index + 1 < F) ? p.Index + 1 : p.Index;
  };
  vtkPointData* pd = in.Take->GetPointData();
  for (int i = 0; i < pd->GetNumberOfArrays(); ++i)
  {
    vtkAbstractArray* a = pd->GetAbstractArray(i);
    if (!a || !a->GetName() || std::strcmp(a->GetName(), mocap::arrays::Valid) == 0 ||
        std::strcmp(a->GetName(), mocap::arrays::Orientation) == 0)
    {
      continue;
    }
    auto o = NewLike(a, static_cast<vtkIdType>(G * J));
    for (long long g = 0; g < G; ++g)
    {
      CopyTuples(o, static_cast<vtkIdType>(g * J), J, static_cast<vtkIdType>(nearest(g) * J), a);
    }
    take->GetPointData()->AddArray(o);
  }
  vtkFieldData* fd = in.Take->GetFieldData();
  for (int i = 0; i < fd->GetNumberOfArrays(); ++i)
  {
    vtkAbstractArray* a = fd->GetAbstractArray(i);
    if (!a || !a->GetName() || std::strcmp(a->GetName(), mocap::arrays::FrameRate) == 0)
    {
      continue;
    }
    if (std::strcmp(a->GetName(), "TRC:BlankSamples") == 0 ||
        std::strcmp(a->GetName(), "FrameNumbers") == 0 ||
        std::strcmp(a->GetName(), "FrameTimes") == 0)
    {
      continue; // they describe the rows of the file read, which resampling replaces
    }
    if (IsPerFrameFieldArray(a->GetName(), a->GetNumberOfTuples(), F))
    {
      auto o = NewLike(a, static_cast<vtkIdType>(G));
      for (long long g = 0; g < G; ++g)
      {
        CopyTuples(o, static_cast<vtkIdType>(g), 1, static_cast<vtkIdType>(nearest(g)), a);
      }
      take->GetFieldData()->AddArray(o);
    }
    else
    {
      take->GetFieldData()->AddArray(a);
    }
  }
  vtkFieldData* tfd = take->GetFieldData();
  if (tfd->GetAbstractArray("C3D:POINT:RATE"))
  {
    SetParameterValues(tfd, "C3D:POINT:RATE", { rate });
  }
  UpdateC3DFrameCounts(take);

  vtkSmartPointer<vtkTable> analog;
  const long long S = AnalogPerFrame(in);
  if (S < 0)
  {
    error = "the analog table does not have a whole number of samples a frame";
    return false;
  }
  if (S > 0)
  {
    const double fromRate = S * v.FrameRate(), toRate = S * rate;
    const auto aplaces = ResamplePlaces(F * S, fromRate, G * S, toRate);
    analog = vtkSmartPointer<vtkTable>::New();
    for (vtkIdType col = 0; col < in.Analog->GetNumberOfColumns(); ++col)
    {
      vtkAbstractArray* c = in.Analog->GetColumn(col);
      auto* d = vtkDataArray::SafeDownCast(c);
      const char* name = in.Analog->GetColumnName(col);
      vtkNew<vtkDoubleArray> o;
      o->SetName(name);
      o->SetNumberOfValues(static_cast<vtkIdType>(G * S));
      if (col == 0 && name && std::string(name) == "Time")
      {
        for (vtkIdType r = 0; r < o->GetNumberOfValues(); ++r)
        {
          o->SetValue(r, v.StartTime() + static_cast<double>(r) / toRate);
        }
      }
      else if (d)
      {
        std::vector<double> x(static_cast<std::size_t>(F * S));
        for (vtkIdType r = 0; r < static_cast<vtkIdType>(x.size()); ++r)
        {
          x[r] = d->GetComponent(r, 0);
        }
        ResampleCubic(x.data(), 1, F * S, aplaces, o->GetPointer(0));
      }
      else
      {
        continue;
      }
      analog->AddColumn(o);
    }
    vtkFieldData* afd = in.Analog->GetFieldData();
    for (int i = 0; i < afd->GetNumberOfArrays(); ++i)
    {
      analog->GetFieldData()->AddArray(afd->GetAbstractArray(i));
    }
    vtkMocapTake::SetFieldDouble(tfd, "AnalogRate", toRate);
    if (tfd->GetAbstractArray("C3D:ANALOG:RATE"))
    {
      SetParameterValues(tfd, "C3D:ANALOG:RATE", { toRate });
    }
  }
  out.Take = take;
  out.Analog = analog;
  AppendHistory(take,
                "resample " + std::to_string(F) + " frames at " + std::to_string(v.FrameRate()) +
                  " Hz to " + std::to_string(G) + " frames at " + std::to_string(rate) +
                  " Hz (positions cubic, orientations slerp)");
  const std::string check = vtkMocapTake::Validate(take);
  if (!check.empty())
  {
    error = "the resampled take is not sound: " + check;
    return false;
  }
  return true;
}
} // namespace edit
} // namespace mocap
