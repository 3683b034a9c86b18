#include "MocapDatabase.h"

#include "MocapAtomicFile.h"
#include "MocapHDF5File.h"
#include "MocapMotionIndexKernels.h"
#include "MocapTakeArrays.h"
#include "vtkMocapBodyMap.h"
#include "vtkMocapHDF5Reader.h"
#include "vtkMocapHDF5Writer.h"
#include "vtkMocapKeyFrames.h"
#include "vtkMocapMotionIndex.h"
#include "vtkMocapTake.h"

#include "vtkAbstractArray.h"
#include "vtkCallbackCommand.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkErrorCode.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkUnsignedCharArray.h"

#include <nlohmann/json.hpp>
#include <openssl/evp.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

namespace fs = std::filesystem;
using nlohmann::json;

namespace mocap
{
namespace db
{
namespace
{
constexpr const char* SeriesMagic = "MCSERIES";
const char* const Statistics[] = { "min", "max", "mean", "p05", "p50", "p95", "range" };

// Collects the error messages of an algorithm and its executive instead of printing them.
class QuietErrors
{
public:
  explicit QuietErrors(vtkAlgorithm* algorithm)
  {
    this->Callback->SetClientData(this);
    this->Callback->SetCallback(&QuietErrors::Collect);
    this->Objects.push_back(algorithm);
    this->Objects.push_back(algorithm->GetExecutive());
    for (vtkObject* o : this->Objects)
    {
      this->Tags.push_back(o->AddObserver(vtkCommand::ErrorEvent, this->Callback));
      this->Tags.push_back(o->AddObserver(vtkCommand::WarningEvent, this->Callback));
    }
  }
  ~QuietErrors()
  {
    for (std::size_t i = 0; i < this->Objects.size(); ++i)
    {
      this->Objects[i]->RemoveObserver(this->Tags[2 * i]);
      this->Objects[i]->RemoveObserver(this->Tags[2 * i + 1]);
    }
  }
  QuietErrors(const QuietErrors&) = delete;
  QuietErrors& operator=(const QuietErrors&) = delete;
  const std::string& First() const { return this->Message; }

private:
  static void Collect(vtkObject*, unsigned long event, void* client, void* data)
  {
    auto* self = static_cast<QuietErrors*>(client);
    if (event == vtkCommand::ErrorEvent && self->Message.empty() && data)
    {
      self->Message = static_cast<const char*>(data);
      // VTK's text: "ERROR: In file, line N\nclass (0x...): message"; keep the message.
      const std::size_t colon = self->Message.find("): ");
      if (colon != std::string::npos)
      {
        self->Message = self->Message.substr(colon + 3);
      }
      while (!self->Message.empty() &&
        (self->Message.back() == '\n' || self->Message.back() == ' '))
      {
        self->Message.pop_back();
      }
    }
  }
  vtkNew<vtkCallbackCommand> Callback;
  std::vector<vtkObject*> Objects;
  std::vector<unsigned long> Tags;
  std::string Message;
};

std::string NowUTC()
{
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char text[32];
  std::strftime(text, sizeof(text), "%Y-%m-%dT%H:%M:%SZ", &tm);
  return text;
}

bool ReadWholeFile(const std::string& path, std::string& bytes, std::string& error)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    error = path + ": cannot open (" + std::strerror(errno) + ")";
    return false;
  }
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad())
  {
    error = path + ": cannot read";
    return false;
  }
  bytes = s.str();
  return true;
}

json RecordToJSON(const TakeRecord& r)
{
  const TakeFeatures& f = r.Features;
  json j;
  j["name"] = r.Name;
  j["id"] = r.Id;
  j["frames"] = f.Frames;
  j["frame_rate"] = f.FrameRate;
  j["duration"] = f.Duration;
  j["start_time"] = f.StartTime;
  j["joints"] = f.Joints;
  j["format"] = r.Format;
  j["source"] = r.Source;
  j["source_size"] = r.SourceSize;
  j["source_sha256"] = r.SourceSHA256;
  j["take_sha256"] = r.TakeSHA256;
  j["series_sha256"] = r.SeriesSHA256;
  j["series_length"] = r.SeriesLength;
  j["series_rows"] = r.SeriesRows;
  j["added"] = r.Added;
  j["tags"] = r.Tags;
  j["marker_set"] = f.MarkerSet;
  json meta = json::object();
  for (const auto& m : r.Metadata)
  {
    meta[m.first] = m.second;
  }
  j["metadata"] = meta;
  const double samples = static_cast<double>(f.Gaps.Samples);
  j["gaps"] = { { "samples", f.Gaps.Samples }, { "missing", f.Gaps.Missing },
    { "filled", f.Gaps.Filled }, { "gaps", f.Gaps.Gaps }, { "longest_gap", f.Gaps.LongestGap },
    { "missing_fraction", samples > 0 ? f.Gaps.Missing / samples : 0.0 } };
  json rows = json::array();
  for (const RowStatistics& s : f.Rows)
  {
    rows.push_back({ { "name", s.Name }, { "samples", s.Samples }, { "min", s.Min },
      { "max", s.Max }, { "mean", s.Mean }, { "p05", s.P05 }, { "p50", s.P50 },
      { "p95", s.P95 } });
  }
  j["index_rows"] = rows;
  j["key_frames"] = f.KeyFrames;
  return j;
}

// `named` false: a prepared take's record, which has no id yet.
bool RecordFromJSON(const json& j, TakeRecord& r, std::string& error, bool named = true)
{
  try
  {
    r.Name = j.at("name").get<std::string>();
    r.Id = j.at("id").get<std::string>();
    TakeFeatures& f = r.Features;
    f.Frames = j.at("frames").get<std::int64_t>();
    f.FrameRate = j.at("frame_rate").get<double>();
    f.Duration = j.at("duration").get<double>();
    f.StartTime = j.at("start_time").get<double>();
    f.Joints = j.at("joints").get<std::int64_t>();
    r.Format = j.at("format").get<std::string>();
    r.Source = j.at("source").get<std::string>();
    r.SourceSize = j.at("source_size").get<std::uint64_t>();
    r.SourceSHA256 = j.at("source_sha256").get<std::string>();
    r.TakeSHA256 = j.at("take_sha256").get<std::string>();
    r.SeriesSHA256 = j.at("series_sha256").get<std::string>();
    r.SeriesLength = j.at("series_length").get<std::uint64_t>();
    r.SeriesRows = j.at("series_rows").get<std::uint64_t>();
    r.Added = j.at("added").get<std::string>();
    r.Tags = j.at("tags").get<std::vector<std::string>>();
    f.MarkerSet = j.at("marker_set").get<std::string>();
    r.Metadata.clear();
    for (const auto& item : j.at("metadata").items())
    {
      r.Metadata.emplace_back(item.key(), item.value().get<std::string>());
    }
    const json& g = j.at("gaps");
    f.Gaps.Samples = g.at("samples").get<std::uint64_t>();
    f.Gaps.Missing = g.at("missing").get<std::uint64_t>();
    f.Gaps.Filled = g.at("filled").get<std::uint64_t>();
    f.Gaps.Gaps = g.at("gaps").get<std::uint64_t>();
    f.Gaps.LongestGap = g.at("longest_gap").get<std::uint64_t>();
    f.Rows.clear();
    for (const json& s : j.at("index_rows"))
    {
      RowStatistics row;
      row.Name = s.at("name").get<std::string>();
      row.Samples = s.at("samples").get<std::uint64_t>();
      row.Min = s.at("min").get<double>();
      row.Max = s.at("max").get<double>();
      row.Mean = s.at("mean").get<double>();
      row.P05 = s.at("p05").get<double>();
      row.P50 = s.at("p50").get<double>();
      row.P95 = s.at("p95").get<double>();
      f.Rows.push_back(row);
    }
    f.KeyFrames = j.at("key_frames").get<std::vector<std::int64_t>>();
  }
  catch (const json::exception& e)
  {
    error = std::string("a take record is malformed (") + e.what() + ")";
    return false;
  }
  if (named && (r.Id.empty() || r.Id.find_first_not_of("0123456789") != std::string::npos))
  {
    error = "take '" + r.Name + "' has a malformed id '" + r.Id + "'";
    return false;
  }
  return true;
}

// Small field-data arrays as text, for the catalog (the take file keeps everything).
std::vector<std::pair<std::string, std::string>> Metadata(vtkPolyData* take)
{
  std::vector<std::pair<std::string, std::string>> out;
  vtkFieldData* fd = take->GetFieldData();
  const vtkIdType frames = vtkMocapTake::GetNumberOfFrames(take);
  for (int i = 0; i < fd->GetNumberOfArrays(); ++i)
  {
    vtkAbstractArray* a = fd->GetAbstractArray(i);
    if (!a || !a->GetName() || a->GetNumberOfValues() == 0 || a->GetNumberOfValues() > 8 ||
      (frames > 8 && a->GetNumberOfTuples() == frames))
    {
      continue;
    }
    std::string text;
    for (vtkIdType v = 0; v < a->GetNumberOfValues(); ++v)
    {
      if (v > 0)
      {
        text += ", ";
      }
      text += a->GetVariantValue(v).ToString();
    }
    if (text.size() <= 256)
    {
      out.emplace_back(a->GetName(), text);
    }
  }
  return out;
}

// A new series file (never an existing one), not fsynced: Commit syncs the file system once
// before the catalog names it.
bool WriteSeriesFile(const std::string& path, const std::vector<float>& series,
  std::size_t rows, std::string& error)
{
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0)
  {
    error = path + ": cannot create (" + std::strerror(errno) + ")";
    return false;
  }
  const std::uint64_t header[2] = { rows, rows ? series.size() / rows : 0 };
  std::string bytes(SeriesMagic, 8);
  bytes.append(reinterpret_cast<const char*>(header), sizeof(header));
  bytes.append(reinterpret_cast<const char*>(series.data()), series.size() * sizeof(float));
  if (!WriteAll(fd, bytes.data(), bytes.size(), error))
  {
    error = path + ": " + error;
    ::close(fd);
    ::unlink(path.c_str());
    return false;
  }
  if (::close(fd) != 0)
  {
    error = path + ": cannot write (" + std::strerror(errno) + ")";
    ::unlink(path.c_str());
    return false;
  }
  return true;
}

// Replace `path` by `text`, atomically (the catalog is only ever replaced this way).
bool WriteText(const std::string& path, const std::string& text, std::string& error)
{
  return mocap::WriteAtomically(
    path,
    [&](const std::string& temporary, std::string& err) {
      std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
      out << text;
      out.flush();
      if (!out)
      {
        err = path + ": cannot write";
        return false;
      }
      return true;
    },
    error);
}

std::string Hex(const unsigned char* bytes, unsigned int n)
{
  static const char digits[] = "0123456789abcdef";
  std::string s;
  for (unsigned int i = 0; i < n; ++i)
  {
    s += digits[bytes[i] >> 4];
    s += digits[bytes[i] & 15];
  }
  return s;
}

std::string RowFieldName(const std::string& row, const char* statistic)
{
  return row + "." + statistic;
}
} // namespace

bool IsQueryField(const std::string& name, bool& isNumber)
{
  static const std::set<std::string> numbers = { "frames", "joints", "frame_rate", "duration",
    "start_time", "missing_fraction", "filled_fraction", "gaps", "longest_gap", "key_frames",
    "source_size" };
  static const std::set<std::string> texts = { "name", "format", "tag", "source", "marker_set",
    "units", "up_axis", "id" };
  if (numbers.count(name))
  {
    isNumber = true;
    return true;
  }
  if (texts.count(name))
  {
    isNumber = false;
    return true;
  }
  const std::size_t dot = name.find('.');
  if (dot == std::string::npos)
  {
    return false;
  }
  index::Feature feature;
  if (!index::FeatureFromName(name.substr(0, dot), feature) ||
    index::FeatureName(feature) != name.substr(0, dot))
  {
    return false;
  }
  const std::string statistic = name.substr(dot + 1);
  for (const char* s : Statistics)
  {
    if (statistic == s)
    {
      isNumber = true;
      return true;
    }
  }
  return false;
}

QueryRecord MakeQueryRecord(const TakeRecord& r)
{
  QueryRecord q;
  const TakeFeatures& f = r.Features;
  q.Numbers["frames"] = static_cast<double>(f.Frames);
  q.Numbers["joints"] = static_cast<double>(f.Joints);
  q.Numbers["frame_rate"] = f.FrameRate;
  q.Numbers["duration"] = f.Duration;
  q.Numbers["start_time"] = f.StartTime;
  q.Numbers["source_size"] = static_cast<double>(r.SourceSize);
  const double samples = static_cast<double>(f.Gaps.Samples);
  q.Numbers["missing_fraction"] = samples > 0 ? f.Gaps.Missing / samples : 0.0;
  q.Numbers["filled_fraction"] = samples > 0 ? f.Gaps.Filled / samples : 0.0;
  q.Numbers["gaps"] = static_cast<double>(f.Gaps.Gaps);
  q.Numbers["longest_gap"] = static_cast<double>(f.Gaps.LongestGap);
  if (!f.MarkerSet.empty())
  {
    q.Numbers["key_frames"] = static_cast<double>(f.KeyFrames.size());
  }
  for (const RowStatistics& s : f.Rows)
  {
    if (s.Samples == 0)
    {
      continue;
    }
    q.Numbers[RowFieldName(s.Name, "min")] = s.Min;
    q.Numbers[RowFieldName(s.Name, "max")] = s.Max;
    q.Numbers[RowFieldName(s.Name, "mean")] = s.Mean;
    q.Numbers[RowFieldName(s.Name, "p05")] = s.P05;
    q.Numbers[RowFieldName(s.Name, "p50")] = s.P50;
    q.Numbers[RowFieldName(s.Name, "p95")] = s.P95;
    q.Numbers[RowFieldName(s.Name, "range")] = s.Max - s.Min;
  }
  q.Texts["name"] = { r.Name };
  q.Texts["id"] = { r.Id };
  q.Texts["format"] = { r.Format };
  q.Texts["source"] = { r.Source };
  q.Texts["tag"] = r.Tags;
  if (!f.MarkerSet.empty())
  {
    q.Texts["marker_set"] = { f.MarkerSet };
  }
  for (const auto& m : r.Metadata)
  {
    if (m.first == "Units")
    {
      q.Texts["units"] = { m.second };
    }
    else if (m.first == "UpAxis")
    {
      q.Texts["up_axis"] = { m.second };
    }
  }
  return q;
}

std::string RecordsToJSON(const std::vector<const TakeRecord*>& records, int indent)
{
  json array = json::array();
  for (const TakeRecord* r : records)
  {
    array.push_back(RecordToJSON(*r));
  }
  return array.dump(indent, ' ', false, json::error_handler_t::replace);
}

namespace
{
// A record's `list --json` object as RecordsToJSON(..., 1) prints it inside the array.
std::string IndentedRecord(const TakeRecord& r)
{
  const std::string text = RecordToJSON(r).dump(1, ' ', false, json::error_handler_t::replace);
  std::string out = " ";
  out.reserve(text.size() + text.size() / 16);
  for (char c : text)
  {
    out += c;
    if (c == '\n')
    {
      out += ' ';
    }
  }
  return out;
}
} // namespace

bool FileSHA256(const std::string& path, std::string& digest, std::string& error)
{
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0)
  {
    error = path + ": cannot open (" + std::strerror(errno) + ")";
    return false;
  }
  EVP_MD_CTX* context = EVP_MD_CTX_new();
  EVP_DigestInit_ex(context, EVP_sha256(), nullptr);
  std::vector<char> buffer(1 << 20);
  bool ok = true;
  for (;;)
  {
    const ssize_t n = ::read(fd, buffer.data(), buffer.size());
    if (n < 0 && errno == EINTR)
    {
      continue;
    }
    if (n < 0)
    {
      error = path + ": cannot read (" + std::strerror(errno) + ")";
      ok = false;
      break;
    }
    if (n == 0)
    {
      break;
    }
    EVP_DigestUpdate(context, buffer.data(), static_cast<std::size_t>(n));
  }
  unsigned char md[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  EVP_DigestFinal_ex(context, md, &length);
  EVP_MD_CTX_free(context);
  ::close(fd);
  if (ok)
  {
    digest = Hex(md, length);
  }
  return ok;
}

bool ComputeFeatures(vtkPolyData* take, TakeFeatures& features, std::vector<float>& series,
  std::size_t& seriesRows, std::string& error)
{
  const std::string problem = vtkMocapTake::Validate(take);
  if (!problem.empty())
  {
    error = "not a take: " + problem;
    return false;
  }
  features = TakeFeatures();
  series.clear();
  seriesRows = 0;
  features.Frames = vtkMocapTake::GetNumberOfFrames(take);
  features.Joints = vtkMocapTake::GetNumberOfJoints(take);
  features.FrameRate = vtkMocapTake::GetFrameRate(take);
  features.StartTime = vtkMocapTake::GetStartTime(take);
  features.Duration = features.FrameRate > 0 ? features.Frames / features.FrameRate : 0.0;
  // A take whose frames keep their own times off the rate's grid (a TRC's Time column:
  // OpenSim's std_walking2_markers keeps every 10th row's time at "250 Hz") lasts from its
  // first time to its last. Times on the grid (to a quarter frame) keep frames / rate, so
  // a TRC and the C3D it came from agree.
  auto* times = vtkDataArray::SafeDownCast(
    take->GetFieldData()->GetAbstractArray(mocap::arrays::FrameTimes));
  if (times && features.Frames > 0 && features.FrameRate > 0 &&
    times->GetNumberOfTuples() == features.Frames && times->GetNumberOfComponents() == 1)
  {
    const double first = times->GetComponent(0, 0);
    const double last = times->GetComponent(features.Frames - 1, 0);
    bool offGrid = false;
    for (vtkIdType f = 0; f < features.Frames && !offGrid; ++f)
    {
      const double expected = first + static_cast<double>(f) / features.FrameRate;
      offGrid = !(std::fabs(times->GetComponent(f, 0) - expected) <= 0.25 / features.FrameRate);
    }
    if (offGrid && std::isfinite(first) && std::isfinite(last) && last >= first)
    {
      features.Duration = last - first;
    }
  }
  if (auto* valid =
        vtkUnsignedCharArray::SafeDownCast(take->GetPointData()->GetArray("Valid")))
  {
    features.Gaps = SummariseValid(valid->GetPointer(0), static_cast<std::size_t>(features.Frames),
      static_cast<std::size_t>(features.Joints));
  }
  if (features.Frames < 1 || !(features.FrameRate > 0))
  {
    return true;
  }
  // The motion index, when a built-in body map fits (takes it does not fit simply have none).
  vtkNew<vtkMocapBodyMap> bodyMap;
  mocap::body::BodyMap map;
  std::string why;
  if (!bodyMap->Resolve(take, index::RequiredRoles(index::AllFeatures()), map, why))
  {
    return true;
  }
  vtkNew<vtkMocapMotionIndex> motionIndex;
  motionIndex->SetBodyMap(bodyMap);
  motionIndex->SetInputData(take);
  {
    QuietErrors quiet(motionIndex);
    motionIndex->Update();
    if (!quiet.First().empty())
    {
      return true; // no index for this take; the rest of the features stand
    }
  }
  vtkImageData* image = motionIndex->GetOutput();
  auto* angles = vtkDoubleArray::SafeDownCast(image->GetPointData()->GetArray("Angle"));
  auto* names =
    vtkStringArray::SafeDownCast(image->GetFieldData()->GetAbstractArray("RowNames"));
  if (!angles || !names)
  {
    return true;
  }
  features.MarkerSet = vtkMocapTake::GetFieldString(image->GetFieldData(), "BodyMap");
  if (features.MarkerSet.empty())
  {
    features.MarkerSet = "auto";
  }
  const std::size_t F = static_cast<std::size_t>(features.Frames);
  const std::size_t R = static_cast<std::size_t>(names->GetNumberOfValues());
  for (std::size_t r = 0; r < R; ++r)
  {
    features.Rows.push_back(SummariseRow(names->GetValue(static_cast<vtkIdType>(r)),
      angles->GetPointer(0) + r * F, F));
  }
  seriesRows = R;
  ResampleRows(angles->GetPointer(0), R, F, features.FrameRate, series);

  vtkNew<vtkMocapKeyFrames> keys;
  keys->SetInputData(image);
  {
    QuietErrors quiet(keys);
    keys->Update();
    if (quiet.First().empty())
    {
      vtkTable* table = keys->GetOutput();
      if (auto* frames = vtkIdTypeArray::SafeDownCast(table->GetColumnByName("Frame")))
      {
        for (vtkIdType i = 0; i < frames->GetNumberOfValues(); ++i)
        {
          features.KeyFrames.push_back(frames->GetValue(i));
        }
      }
    }
  }
  return true;
}

bool ComputeQuerySeries(vtkPolyData* take, long long first, long long last,
  std::vector<float>& series, std::size_t& rows, std::string& error)
{
  const std::string problem = vtkMocapTake::Validate(take);
  if (!problem.empty())
  {
    error = "not a take: " + problem;
    return false;
  }
  const long long frames = vtkMocapTake::GetNumberOfFrames(take);
  if (last < 0)
  {
    last = frames - 1;
  }
  if (first < 0 || first > last || last >= frames)
  {
    error = "frames " + std::to_string(first) + ":" + std::to_string(last) +
      " are not within the take's 0:" + std::to_string(frames - 1);
    return false;
  }
  vtkNew<vtkMocapMotionIndex> motionIndex;
  motionIndex->SetInputData(take);
  {
    QuietErrors quiet(motionIndex);
    motionIndex->Update();
    if (!quiet.First().empty())
    {
      error = "no motion index: " + quiet.First();
      return false;
    }
  }
  vtkImageData* image = motionIndex->GetOutput();
  auto* angles = vtkDoubleArray::SafeDownCast(image->GetPointData()->GetArray("Angle"));
  if (!angles)
  {
    error = "no motion index";
    return false;
  }
  const std::size_t F = static_cast<std::size_t>(frames);
  rows = static_cast<std::size_t>(angles->GetNumberOfTuples()) / F;
  const std::size_t n = static_cast<std::size_t>(last - first + 1);
  std::vector<double> clip(rows * n);
  for (std::size_t r = 0; r < rows; ++r)
  {
    std::copy_n(angles->GetPointer(0) + r * F + first, n, clip.data() + r * n);
  }
  ResampleRows(clip.data(), rows, n, vtkMocapTake::GetFrameRate(take), series);
  return true;
}

Database::~Database()
{
  this->Unlock();
}

bool Database::Exists(const std::string& path)
{
  std::error_code ec;
  return fs::is_regular_file(fs::path(path) / CatalogFile, ec);
}

bool Database::Create(const std::string& path, std::string& error)
{
  std::error_code ec;
  if (fs::exists(path, ec))
  {
    if (!fs::is_directory(path, ec))
    {
      error = path + ": exists and is not a folder";
      return false;
    }
    if (!fs::is_empty(path, ec))
    {
      error = path + (Exists(path) ? ": is already a database" : ": is a folder that is not empty");
      return false;
    }
  }
  for (const char* sub : { "", "takes", "series" })
  {
    fs::create_directories(fs::path(path) / sub, ec);
    if (ec)
    {
      error = path + ": cannot create (" + ec.message() + ")";
      return false;
    }
  }
  json catalog = { { "format", CatalogFormat },
    { "version", std::to_string(CatalogMajor) + "." + std::to_string(CatalogMinor) },
    { "next_id", 1 }, { "takes", json::array() } };
  const std::vector<std::uint8_t> bytes = json::to_msgpack(catalog);
  return WriteText((fs::path(path) / CatalogFile).string(),
    std::string(bytes.begin(), bytes.end()), error);
}

bool Database::Open(const std::string& path, std::string& error)
{
  this->Unlock();
  this->Folder = path;
  return this->ReadCatalog(error);
}

bool Database::ReadCatalog(std::string& error)
{
  const std::string path = (fs::path(this->Folder) / CatalogFile).string();
  std::error_code ec;
  if (!fs::is_directory(this->Folder, ec))
  {
    error = this->Folder + ": no such database folder";
    return false;
  }
  if (!fs::is_regular_file(path, ec))
  {
    error = this->Folder + ": not a take database (no " + CatalogFile + "; make one with "
      "'mocap-db create')";
    return false;
  }
  std::string text;
  if (!ReadWholeFile(path, text, error))
  {
    return false;
  }
  json catalog;
  try
  {
    catalog = json::from_msgpack(text);
  }
  catch (const json::exception& e)
  {
    error = path + ": the catalog is damaged (" + e.what() + ")";
    return false;
  }
  try
  {
    if (catalog.at("format").get<std::string>() != CatalogFormat)
    {
      error = path + ": not a MocapVTK take database catalog";
      return false;
    }
    const std::string version = catalog.at("version").get<std::string>();
    if (std::atoi(version.c_str()) != CatalogMajor)
    {
      error = path + ": catalog version " + version + " is not one this program reads (1.x)";
      return false;
    }
    this->NextId = catalog.at("next_id").get<std::uint64_t>();
    this->Records.clear();
    for (const json& j : catalog.at("takes"))
    {
      TakeRecord r;
      if (!RecordFromJSON(j, r, error))
      {
        error = path + ": " + error;
        return false;
      }
      this->Records.push_back(std::move(r));
    }
  }
  catch (const json::exception& e)
  {
    error = path + ": the catalog is damaged (" + e.what() + ")";
    return false;
  }
  return true;
}

const TakeRecord* Database::Find(const std::string& name) const
{
  for (const TakeRecord& r : this->Records)
  {
    if (r.Name == name)
    {
      return &r;
    }
  }
  return nullptr;
}

std::string Database::TakeFile(const TakeRecord& record) const
{
  return (fs::path(this->Folder) / "takes" / (record.Id + ".h5")).string();
}

std::string Database::SeriesFile(const TakeRecord& record) const
{
  return (fs::path(this->Folder) / "series" / (record.Id + ".f32")).string();
}

bool Database::Select(
  const std::string& query, std::vector<const TakeRecord*>& out, std::string& error) const
{
  Query q;
  if (!q.Parse(query, &IsQueryField, error))
  {
    error = "query: " + error;
    return false;
  }
  out.clear();
  for (const TakeRecord& r : this->Records)
  {
    if (q.Matches(MakeQueryRecord(r)))
    {
      out.push_back(&r);
    }
  }
  return true;
}

bool Database::Lock(std::string& error)
{
  if (this->LockDescriptor >= 0)
  {
    return true;
  }
  const std::string path = (fs::path(this->Folder) / "lock").string();
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644);
  if (fd < 0)
  {
    error = path + ": cannot open the writers' lock (" + std::strerror(errno) + ")";
    return false;
  }
  while (::flock(fd, LOCK_EX) != 0)
  {
    if (errno != EINTR)
    {
      error = path + ": cannot take the writers' lock (" + std::strerror(errno) + ")";
      ::close(fd);
      return false;
    }
  }
  this->LockDescriptor = fd;
  if (!this->ReadCatalog(error))
  {
    this->Unlock();
    return false;
  }
  // Files no catalog entry names are leftovers of a writer that was killed: remove them.
  std::set<std::string> known;
  for (const TakeRecord& r : this->Records)
  {
    known.insert(r.Id + ".h5");
    known.insert(r.Id + ".f32");
  }
  std::error_code ec;
  for (const char* sub : { "takes", "series" })
  {
    for (const auto& entry : fs::directory_iterator(fs::path(this->Folder) / sub, ec))
    {
      if (!known.count(entry.path().filename().string()))
      {
        fs::remove(entry.path(), ec);
      }
    }
  }
  this->Dirty = false;
  this->Removed.clear();
  return true;
}

void Database::Unlock()
{
  if (this->LockDescriptor >= 0)
  {
    ::flock(this->LockDescriptor, LOCK_UN);
    ::close(this->LockDescriptor);
    this->LockDescriptor = -1;
  }
}

std::string Database::NewId()
{
  char text[32];
  std::snprintf(text, sizeof(text), "%06llu", static_cast<unsigned long long>(this->NextId++));
  return text;
}

std::string PreparedTakeToBytes(const PreparedTake& prepared)
{
  const json j = { { "record", RecordToJSON(prepared.Record) },
    { "take_file", prepared.PendingTakeFile }, { "series_file", prepared.PendingSeriesFile } };
  const std::vector<std::uint8_t> bytes = json::to_msgpack(j);
  return std::string(bytes.begin(), bytes.end());
}

bool PreparedTakeFromBytes(const std::string& bytes, PreparedTake& prepared, std::string& error)
{
  try
  {
    const json j = json::from_msgpack(bytes);
    prepared.PendingTakeFile = j.at("take_file").get<std::string>();
    prepared.PendingSeriesFile = j.at("series_file").get<std::string>();
    return RecordFromJSON(j.at("record"), prepared.Record, error, false);
  }
  catch (const json::exception& e)
  {
    error = std::string("a prepared take is malformed (") + e.what() + ")";
    return false;
  }
}

std::string Database::FindSource(const std::string& sourceSHA256, const std::string& name) const
{
  for (const TakeRecord& r : this->Records)
  {
    // The same bytes again (under the same requested name, for files of several takes).
    if (r.SourceSHA256 == sourceSHA256 &&
      (name.empty() || r.Name == name || r.Name.rfind(name + "-", 0) == 0))
    {
      return r.Name;
    }
  }
  return std::string();
}

bool Database::Add(vtkPolyData* take, vtkTable* analog, const std::string& source,
  const std::string& format, const std::string& name, const std::string& sourceSHA256,
  std::string& addedName, std::string& skipped, std::string& error)
{
  skipped.clear();
  if (this->LockDescriptor < 0)
  {
    error = "the database is not locked for writing";
    return false;
  }
  std::string sha = sourceSHA256;
  if (sha.empty() && !FileSHA256(source, sha, error))
  {
    return false;
  }
  skipped = this->FindSource(sha, name);
  if (!skipped.empty())
  {
    return true;
  }
  PreparedTake prepared;
  return this->Prepare(take, analog, source, format, sha, prepared, error) &&
    this->Register(prepared, name, addedName, skipped, error);
}

bool Database::Prepare(vtkPolyData* take, vtkTable* analog, const std::string& source,
  const std::string& format, const std::string& sourceSHA256, PreparedTake& prepared,
  std::string& error) const
{
  prepared = PreparedTake();
  TakeRecord& record = prepared.Record;
  record.SourceSHA256 = sourceSHA256;
  std::error_code ec;
  const fs::path absolute = fs::absolute(source, ec);
  record.Source = absolute.lexically_normal().string();
  std::vector<float> series;
  std::size_t rows = 0;
  if (!ComputeFeatures(take, record.Features, series, rows, error))
  {
    error = source + ": " + error;
    return false;
  }
  record.Format = format;
  record.SourceSize = fs::file_size(source, ec);
  record.Metadata = Metadata(take);
  record.SeriesRows = rows;
  record.SeriesLength = rows ? series.size() / rows : 0;

  // Names no catalog gives (ids are digits), unique across the processes of one `add`; Lock()
  // removes them if this writer is killed before Register.
  static std::atomic<unsigned long long> counter{ 0 };
  const std::string pending = ".adding-" + std::to_string(::getpid()) + "-" + std::to_string(++counter);
  prepared.PendingTakeFile = (fs::path(this->Folder) / "takes" / (pending + ".h5")).string();
  vtkNew<vtkMocapHDF5Writer> writer;
  writer->SetInputData(take);
  if (analog)
  {
    writer->SetAnalogData(analog);
  }
  writer->SetFileName(prepared.PendingTakeFile.c_str());
  writer->SetTakeName("take");
  {
    // Durability comes from one syncfs before the catalog names the file (Commit).
    struct DeferSync
    {
      bool Old = mocap::hdf5::GetSyncOnCommit();
      DeferSync() { mocap::hdf5::SetSyncOnCommit(false); }
      ~DeferSync() { mocap::hdf5::SetSyncOnCommit(this->Old); }
    } defer;
    QuietErrors quiet(writer);
    writer->Write();
    if (!writer->GetLastError().empty() || !quiet.First().empty())
    {
      error = writer->GetLastError().empty() ? quiet.First() : writer->GetLastError();
      Discard(prepared);
      return false;
    }
  }
  if (!FileSHA256(prepared.PendingTakeFile, record.TakeSHA256, error))
  {
    Discard(prepared);
    return false;
  }
  if (rows > 0)
  {
    prepared.PendingSeriesFile = (fs::path(this->Folder) / "series" / (pending + ".f32")).string();
    if (!WriteSeriesFile(prepared.PendingSeriesFile, series, rows, error) ||
      !FileSHA256(prepared.PendingSeriesFile, record.SeriesSHA256, error))
    {
      Discard(prepared);
      return false;
    }
  }
  return true;
}

void Database::Discard(const PreparedTake& prepared)
{
  std::error_code ec;
  for (const std::string& file : { prepared.PendingTakeFile, prepared.PendingSeriesFile })
  {
    if (!file.empty())
    {
      fs::remove(file, ec);
    }
  }
}

bool Database::Register(PreparedTake& prepared, const std::string& name, std::string& addedName,
  std::string& skipped, std::string& error)
{
  skipped.clear();
  if (this->LockDescriptor < 0)
  {
    error = "the database is not locked for writing";
    Discard(prepared);
    return false;
  }
  TakeRecord record = prepared.Record;
  // Another take of the same call may have brought the same bytes.
  skipped = this->FindSource(record.SourceSHA256, name);
  if (!skipped.empty())
  {
    Discard(prepared);
    return true;
  }
  std::string base = name.empty() ? fs::path(record.Source).stem().string() : name;
  if (base.empty())
  {
    base = "take";
  }
  record.Name = base;
  for (int n = 2; this->Find(record.Name); ++n)
  {
    record.Name = base + "-" + std::to_string(n);
  }
  record.Id = this->NewId();
  record.Added = NowUTC();
  std::error_code ec;
  fs::rename(prepared.PendingTakeFile, this->TakeFile(record), ec);
  if (!ec && !prepared.PendingSeriesFile.empty())
  {
    fs::rename(prepared.PendingSeriesFile, this->SeriesFile(record), ec);
  }
  if (ec)
  {
    error = this->Folder + ": cannot move the files of '" + record.Name + "' into place (" +
      ec.message() + ")";
    Discard(prepared);
    std::error_code ignored;
    fs::remove(this->TakeFile(record), ignored);
    return false;
  }
  addedName = record.Name;
  this->Records.push_back(std::move(record));
  this->Dirty = true;
  return true;
}

bool Database::Remove(const std::string& name, std::string& error)
{
  if (this->LockDescriptor < 0)
  {
    error = "the database is not locked for writing";
    return false;
  }
  for (auto it = this->Records.begin(); it != this->Records.end(); ++it)
  {
    if (it->Name == name)
    {
      this->Removed.push_back(this->TakeFile(*it));
      this->Removed.push_back(this->SeriesFile(*it));
      this->Records.erase(it);
      this->Dirty = true;
      return true;
    }
  }
  error = this->Folder + ": no take named '" + name + "'";
  return false;
}

bool Database::Tag(
  const std::string& name, const std::vector<std::string>& tags, bool remove, std::string& error)
{
  if (this->LockDescriptor < 0)
  {
    error = "the database is not locked for writing";
    return false;
  }
  for (TakeRecord& r : this->Records)
  {
    if (r.Name != name)
    {
      continue;
    }
    for (const std::string& tag : tags)
    {
      const auto at = std::find(r.Tags.begin(), r.Tags.end(), tag);
      if (remove && at != r.Tags.end())
      {
        r.Tags.erase(at);
      }
      else if (!remove && at == r.Tags.end())
      {
        r.Tags.push_back(tag);
      }
    }
    this->Dirty = true;
    return true;
  }
  error = this->Folder + ": no take named '" + name + "'";
  return false;
}

bool Database::Commit(std::string& error)
{
  if (this->LockDescriptor < 0)
  {
    error = "the database is not locked for writing";
    return false;
  }
  if (!this->Dirty)
  {
    return true;
  }
  json takes = json::array();
  for (const TakeRecord& r : this->Records)
  {
    takes.push_back(RecordToJSON(r));
  }
  json catalog = { { "format", CatalogFormat },
    { "version", std::to_string(CatalogMajor) + "." + std::to_string(CatalogMinor) },
    { "next_id", this->NextId }, { "takes", takes } };
  const std::vector<std::uint8_t> bytes = json::to_msgpack(catalog);
  const std::string text(bytes.begin(), bytes.end());
  const std::string path = (fs::path(this->Folder) / CatalogFile).string();
  // The take and series files written since Lock() reach the disk before the catalog that
  // names them: one syncfs instead of an fsync per file.
  const int folder = ::open(this->Folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (folder < 0 || ::syncfs(folder) != 0)
  {
    error = this->Folder + ": cannot flush the new take files (" + std::strerror(errno) + ")";
    if (folder >= 0)
    {
      ::close(folder);
    }
    return false;
  }
  ::close(folder);
  if (!WriteText(path, text, error))
  {
    return false;
  }
  // The query index follows the catalog; a failure here leaves an index that no longer
  // matches the catalog, which readers recognise and pass over.
  std::string indexError;
  this->WriteQueryIndex(indexError);
  std::error_code ec;
  for (const std::string& file : this->Removed)
  {
    fs::remove(file, ec);
  }
  this->Removed.clear();
  this->Dirty = false;
  return true;
}

bool Database::WriteQueryIndex(std::string& error) const
{
  std::uint64_t identity[4];
  if (!CatalogIdentity((fs::path(this->Folder) / CatalogFile).string(), identity))
  {
    error = this->Folder + ": the catalog cannot be found after writing it";
    return false;
  }
  std::vector<QueryRecord> records;
  std::vector<std::string> texts;
  records.reserve(this->Records.size());
  texts.reserve(this->Records.size());
  for (const TakeRecord& r : this->Records)
  {
    records.push_back(MakeQueryRecord(r));
    texts.push_back(IndentedRecord(r));
  }
  // The format-1 index (msgpack) of earlier versions is no longer read.
  std::error_code ec;
  fs::remove(fs::path(this->Folder) / "mocapdb.index.msgpack", ec);
  try
  {
    return WriteText((fs::path(this->Folder) / QueryIndexFile).string(),
                     QueryIndexBytes(identity, records, texts), error);
  }
  catch (const std::exception& e)
  {
    // The catalog is committed already: an index that cannot be made is only missing.
    error = this->Folder + ": the query index was not written (" + e.what() + ")";
    return false;
  }
}

bool Database::Check(bool deep, std::vector<std::string>& damaged,
  std::vector<std::string>& notes, std::string& error) const
{
  (void)error;
  std::set<std::string> known;
  for (const TakeRecord& r : this->Records)
  {
    known.insert(r.Id + ".h5");
    known.insert(r.Id + ".f32");
    std::string digest, why;
    const std::string takeFile = this->TakeFile(r);
    if (!FileSHA256(takeFile, digest, why))
    {
      damaged.push_back(r.Name + ": take file " + why);
      continue;
    }
    if (digest != r.TakeSHA256)
    {
      damaged.push_back(r.Name + ": take file " + takeFile + " does not match its checksum "
        "(SHA-256 " + digest + ", catalog " + r.TakeSHA256 + ")");
      continue;
    }
    if (!r.SeriesSHA256.empty())
    {
      const std::string seriesFile = this->SeriesFile(r);
      if (!FileSHA256(seriesFile, digest, why))
      {
        damaged.push_back(r.Name + ": index series " + why);
        continue;
      }
      if (digest != r.SeriesSHA256)
      {
        damaged.push_back(r.Name + ": index series " + seriesFile +
          " does not match its checksum");
        continue;
      }
    }
    if (deep)
    {
      vtkNew<vtkPolyData> take;
      vtkNew<vtkTable> analog;
      if (!this->Extract(r.Name, take, analog, why))
      {
        damaged.push_back(r.Name + ": " + why);
      }
    }
  }
  std::error_code ec;
  for (const char* sub : { "takes", "series" })
  {
    for (const auto& entry : fs::directory_iterator(fs::path(this->Folder) / sub, ec))
    {
      if (!known.count(entry.path().filename().string()))
      {
        notes.push_back(entry.path().string() + ": not named by the catalog (left by an "
          "interrupted writer; the next writer removes it)");
      }
    }
  }
  return true;
}

bool Database::Extract(
  const std::string& name, vtkPolyData* take, vtkTable* analog, std::string& error) const
{
  const TakeRecord* r = this->Find(name);
  if (!r)
  {
    error = this->Folder + ": no take named '" + name + "'";
    return false;
  }
  vtkNew<vtkMocapHDF5Reader> reader;
  const std::string file = this->TakeFile(*r);
  reader->SetFileName(file.c_str());
  {
    QuietErrors quiet(reader);
    reader->Update();
    if (reader->GetErrorCode() != vtkErrorCode::NoError || !reader->GetLastError().empty() ||
      !quiet.First().empty())
    {
      error = reader->GetLastError().empty() ? quiet.First() : reader->GetLastError();
      if (error.empty())
      {
        error = file + ": cannot be read";
      }
      return false;
    }
  }
  take->ShallowCopy(reader->GetOutput());
  if (analog && reader->GetAnalogOutput())
  {
    analog->ShallowCopy(reader->GetAnalogOutput());
  }
  return true;
}

bool Database::LoadSeries(const std::vector<const TakeRecord*>& records,
  std::vector<std::vector<float>>& series, std::string& error) const
{
  series.assign(records.size(), {});
  for (std::size_t i = 0; i < records.size(); ++i)
  {
    const TakeRecord& r = *records[i];
    if (r.SeriesSHA256.empty())
    {
      continue;
    }
    const std::string file = this->SeriesFile(r);
    std::string bytes;
    if (!ReadWholeFile(file, bytes, error))
    {
      return false;
    }
    const std::size_t expected = 24 + r.SeriesLength * r.SeriesRows * sizeof(float);
    std::uint64_t header[2] = { 0, 0 };
    if (bytes.size() >= 24)
    {
      std::memcpy(header, bytes.data() + 8, sizeof(header));
    }
    if (bytes.size() != expected || bytes.compare(0, 8, SeriesMagic) != 0 ||
      header[0] != r.SeriesRows || header[1] != r.SeriesLength)
    {
      error = file + ": damaged index series of take '" + r.Name + "' (run mocap-db check)";
      return false;
    }
    series[i].resize(r.SeriesLength * r.SeriesRows);
    std::memcpy(series[i].data(), bytes.data() + 24, series[i].size() * sizeof(float));
  }
  return true;
}

bool Database::Similar(const std::vector<float>& query, std::size_t rows,
  const SearchOptions& options, const std::vector<const TakeRecord*>* candidates,
  std::vector<SimilarMatch>& matches, SearchStatistics* statistics, std::string& error) const
{
  std::vector<const TakeRecord*> all;
  if (!candidates)
  {
    for (const TakeRecord& r : this->Records)
    {
      all.push_back(&r);
    }
    candidates = &all;
  }
  std::vector<const TakeRecord*> usable;
  for (const TakeRecord* r : *candidates)
  {
    if (r->SeriesRows == rows && r->SeriesLength > 0)
    {
      usable.push_back(r);
    }
  }
  std::vector<std::vector<float>> series;
  if (!this->LoadSeries(usable, series, error))
  {
    return false;
  }
  std::vector<SeriesView> views(usable.size());
  for (std::size_t i = 0; i < usable.size(); ++i)
  {
    views[i].Values = series[i].data();
    views[i].Length = usable[i]->SeriesLength;
  }
  const std::size_t m = rows ? query.size() / rows : 0;
  const std::vector<Match> found =
    SearchSubsequences(query.data(), m, rows, views, options, statistics);
  matches.clear();
  for (const Match& f : found)
  {
    const TakeRecord* r = usable[f.Take];
    const double perSample = r->Features.FrameRate / SeriesRate;
    SimilarMatch s;
    s.Take = r;
    s.FirstFrame = std::llround(static_cast<double>(f.Offset) * perSample);
    s.LastFrame = std::min<long long>(r->Features.Frames - 1,
      std::llround(static_cast<double>(f.Offset + f.Length - 1) * perSample));
    s.Distance = f.Distance;
    matches.push_back(s);
  }
  return true;
}
} // namespace db
} // namespace mocap
