#include "vtkMocapDatabase.h"

#include "MocapDatabase.h"

#include "vtkDoubleArray.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

vtkStandardNewMacro(vtkMocapDatabase);

vtkMocapDatabase::vtkMocapDatabase() = default;

vtkMocapDatabase::~vtkMocapDatabase()
{
  this->SetPath(nullptr);
}

void vtkMocapDatabase::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Path: " << (this->Path ? this->Path : "(none)") << "\n";
  os << indent << "NumberOfResults: " << this->NumberOfResults << "\n";
  os << indent << "Band: " << this->Band << "\n";
}

bool vtkMocapDatabase::Open()
{
  this->LastError.clear();
  if (!this->Path || !*this->Path)
  {
    this->LastError = "no Path set";
    return false;
  }
  auto data = std::make_unique<mocap::db::Database>();
  if (!data->Open(this->Path, this->LastError))
  {
    return false;
  }
  this->Data = std::move(data);
  this->OpenedPath = this->Path;
  return true;
}

bool vtkMocapDatabase::EnsureOpen()
{
  if (this->Data && this->Path && this->OpenedPath == this->Path)
  {
    return true;
  }
  return this->Open();
}

int vtkMocapDatabase::GetNumberOfTakes()
{
  return this->EnsureOpen() ? static_cast<int>(this->Data->Takes().size()) : 0;
}

std::string vtkMocapDatabase::GetTakeName(int i)
{
  if (!this->EnsureOpen() || i < 0 || i >= static_cast<int>(this->Data->Takes().size()))
  {
    return "";
  }
  return this->Data->Takes()[static_cast<std::size_t>(i)].Name;
}

bool vtkMocapDatabase::Query(const char* expression, vtkTable* result)
{
  if (!result || !this->EnsureOpen())
  {
    return false;
  }
  std::vector<const mocap::db::TakeRecord*> found;
  if (!this->Data->Select(expression ? expression : "", found, this->LastError))
  {
    return false;
  }
  vtkNew<vtkStringArray> name, format, source, tags;
  vtkNew<vtkIdTypeArray> frames;
  vtkNew<vtkDoubleArray> rate, duration;
  name->SetName("Name");
  frames->SetName("Frames");
  rate->SetName("FrameRate");
  duration->SetName("Duration");
  format->SetName("Format");
  source->SetName("Source");
  tags->SetName("Tags");
  for (const auto* r : found)
  {
    name->InsertNextValue(r->Name);
    frames->InsertNextValue(r->Features.Frames);
    rate->InsertNextValue(r->Features.FrameRate);
    duration->InsertNextValue(r->Features.Duration);
    format->InsertNextValue(r->Format);
    source->InsertNextValue(r->Source);
    std::string joined;
    for (const std::string& t : r->Tags)
    {
      joined += (joined.empty() ? "" : ",") + t;
    }
    tags->InsertNextValue(joined);
  }
  result->Initialize();
  result->AddColumn(name);
  result->AddColumn(frames);
  result->AddColumn(rate);
  result->AddColumn(duration);
  result->AddColumn(format);
  result->AddColumn(source);
  result->AddColumn(tags);
  return true;
}

bool vtkMocapDatabase::Similar(
  vtkPolyData* clip, vtkIdType first, vtkIdType last, vtkTable* result)
{
  if (!clip || !result || !this->EnsureOpen())
  {
    if (!clip || !result)
    {
      this->LastError = "Similar needs a clip and a result table";
    }
    return false;
  }
  std::vector<float> query;
  std::size_t rows = 0;
  if (!mocap::db::ComputeQuerySeries(clip, first, last, query, rows, this->LastError))
  {
    return false;
  }
  mocap::db::SearchOptions options;
  options.Band = this->Band;
  options.Results = static_cast<std::size_t>(this->NumberOfResults);
  std::vector<mocap::db::SimilarMatch> matches;
  if (!this->Data->Similar(query, rows, options, nullptr, matches, nullptr, this->LastError))
  {
    return false;
  }
  vtkNew<vtkStringArray> name;
  vtkNew<vtkIdTypeArray> firstFrame, lastFrame;
  vtkNew<vtkDoubleArray> distance;
  name->SetName("Name");
  firstFrame->SetName("FirstFrame");
  lastFrame->SetName("LastFrame");
  distance->SetName("Distance");
  for (const auto& m : matches)
  {
    name->InsertNextValue(m.Take->Name);
    firstFrame->InsertNextValue(m.FirstFrame);
    lastFrame->InsertNextValue(m.LastFrame);
    distance->InsertNextValue(m.Distance);
  }
  result->Initialize();
  result->AddColumn(name);
  result->AddColumn(firstFrame);
  result->AddColumn(lastFrame);
  result->AddColumn(distance);
  return true;
}

bool vtkMocapDatabase::Extract(const char* name, vtkPolyData* take)
{
  if (!take || !name || !this->EnsureOpen())
  {
    return false;
  }
  return this->Data->Extract(name, take, nullptr, this->LastError);
}

bool vtkMocapDatabase::AddTake(
  vtkPolyData* take, const char* source, const char* format, const char* name)
{
  this->LastError.clear();
  if (!take || !source || !this->Path || !*this->Path)
  {
    this->LastError = "AddTake needs a take, its source file and a Path";
    return false;
  }
  if (!mocap::db::Database::Exists(this->Path) &&
    !mocap::db::Database::Create(this->Path, this->LastError))
  {
    return false;
  }
  mocap::db::Database db;
  std::string added, skipped;
  const bool ok = db.Open(this->Path, this->LastError) && db.Lock(this->LastError) &&
    db.Add(take, nullptr, source, format ? format : "", name ? name : "", "", added, skipped,
      this->LastError) &&
    db.Commit(this->LastError);
  db.Unlock();
  this->Data.reset();
  return ok;
}
