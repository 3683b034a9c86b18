// mocap-db: the take database (Documentation/Database.md). create, add, list, query, extract,
// remove, tag, check, similar, batch. The same `batch` command runs serially, on threads, and
// under mpirun across machines.
#include "MocapAddTakes.h"
#include "MocapApplication.h"
#include "MocapBatchPlan.h"
#include "MocapDatabase.h"
#include "MocapTakeIO.h"
#include "vtkMocapBatch.h"
#include "vtkMocapGapFill.h"
#include "vtkMocapHDF5Reader.h"
#include "vtkMocapIndexStrip.h"
#include "vtkMocapMotionIndex.h"
#include "vtkMocapTake.h"

#include "vtkImageData.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <fstream>
#include <iostream>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

#include <spawn.h>
#include <sys/wait.h>
#include <fcntl.h>
#include <unistd.h>

extern char** environ;

namespace fs = std::filesystem;
using mocap::app::InputError;
using mocap::app::UsageError;

namespace
{
// HDF5 (Debian's serial build) is not thread-safe: threads take turns for reading and writing.
std::mutex HDF5Lock;

// Every readable file under `path` (a file, or a folder walked recursively, in name order).
std::vector<std::string> TakeFiles(const std::string& path)
{
  std::error_code ec;
  if (!fs::is_directory(path, ec))
  {
    return { path };
  }
  const std::vector<std::string> readable = mocap::app::ReadableExtensions();
  std::vector<std::string> files;
  for (auto it = fs::recursive_directory_iterator(path, ec);
       !ec && it != fs::recursive_directory_iterator(); it.increment(ec))
  {
    if (!it->is_regular_file(ec))
    {
      continue;
    }
    const std::string ext = mocap::app::Extension(it->path().string());
    if (std::find(readable.begin(), readable.end(), ext) != readable.end())
    {
      files.push_back(it->path().string());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

// The takes of an .h5 file ("" for any other format: it holds one).
std::vector<std::string> TakesInFile(const std::string& path)
{
  if (mocap::app::Extension(path) != "h5")
  {
    return { "" };
  }
  vtkNew<vtkMocapHDF5Reader> reader;
  reader->SetFileName(path.c_str());
  mocap::app::ClearVTKError();
  reader->UpdateInformation();
  vtkStringArray* names = reader->GetTakeNames();
  if (!names || names->GetNumberOfValues() <= 1)
  {
    return { "" };
  }
  std::vector<std::string> out;
  for (vtkIdType i = 0; i < names->GetNumberOfValues(); ++i)
  {
    out.push_back(names->GetValue(i));
  }
  return out;
}

void OpenOrThrow(mocap::db::Database& db, const std::string& path)
{
  std::string error;
  if (!db.Open(path, error))
  {
    throw InputError(error);
  }
}

std::string Number(double v, int precision = 6)
{
  std::ostringstream s;
  s << std::setprecision(precision) << v;
  return s.str();
}

void PrintTable(const std::vector<const mocap::db::TakeRecord*>& records)
{
  std::printf("%-32s %8s %9s %10s %-7s %s\n", "name", "frames", "rate", "duration", "format",
    "tags");
  for (const auto* r : records)
  {
    std::string tags;
    for (const std::string& t : r->Tags)
    {
      tags += (tags.empty() ? "" : ",") + t;
    }
    std::printf("%-32s %8lld %9s %9ss %-7s %s\n", r->Name.c_str(),
      static_cast<long long>(r->Features.Frames), Number(r->Features.FrameRate).c_str(),
      Number(r->Features.Duration).c_str(), r->Format.c_str(), tags.c_str());
  }
}

bool ParseFrames(const std::string& text, long long& first, long long& last)
{
  const std::size_t colon = text.find(':');
  if (colon == std::string::npos)
  {
    return false;
  }
  try
  {
    std::size_t used = 0;
    first = colon == 0 ? 0 : std::stoll(text.substr(0, colon), &used);
    if (colon != 0 && used != colon)
    {
      return false;
    }
    const std::string tail = text.substr(colon + 1);
    last = tail.empty() ? -1 : std::stoll(tail, &used);
    return tail.empty() || used == tail.size();
  }
  catch (const std::exception&)
  {
    return false;
  }
}

// One batch item: a take of the database, or a file.
struct BatchSource
{
  std::string Name;
  std::string File; // for files
  const mocap::db::TakeRecord* Record = nullptr;
};

bool LoadForBatch(const mocap::db::Database& db, const BatchSource& source,
  mocap::app::LoadedTake& loaded, std::string& error)
{
  std::lock_guard<std::mutex> guard(HDF5Lock);
  if (source.Record)
  {
    loaded.Take = vtkSmartPointer<vtkPolyData>::New();
    loaded.Analog = vtkSmartPointer<vtkTable>::New();
    loaded.Format = source.Record->Format;
    if (!db.Extract(source.Name, loaded.Take, loaded.Analog, error))
    {
      return false;
    }
    if (loaded.Analog->GetNumberOfColumns() == 0)
    {
      loaded.Analog = nullptr;
    }
    return true;
  }
  mocap::app::ReadOptions options;
  return mocap::app::ReadTake(source.File, options, loaded, error);
}

// The figure action: the mocap-figure program (beside this one) on the take's file, its
// messages kept in `log` (the program owns rendering and its private X server).
bool FigureOf(const std::string& input, const std::string& output, const std::string& log,
  std::string& error)
{
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  const std::string program = (self.parent_path() / "mocap-figure").string();
  if (ec || ::access(program.c_str(), X_OK) != 0)
  {
    error = "the figure action needs the mocap-figure program beside mocap-db (" + program + ")";
    return false;
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<std::string> args = { program, input, "-o", output, "--jobs", "1" };
  std::vector<char*> argv;
  for (std::string& a : args)
  {
    argv.push_back(&a[0]);
  }
  argv.push_back(nullptr);
  pid_t child = 0;
  const int started = posix_spawn(&child, program.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  int status = 0;
  if (started != 0 || ::waitpid(child, &status, 0) != child)
  {
    error = "cannot run " + program;
    return false;
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
  {
    std::ifstream in(log);
    std::string line, last;
    while (std::getline(in, line))
    {
      last = line.empty() ? last : line;
    }
    error = last.empty() ? "mocap-figure failed" : last;
    return false;
  }
  fs::remove(log, ec);
  return true;
}

bool IndexPicture(vtkPolyData* take, const std::string& path, std::string& error)
{
  vtkNew<vtkMocapMotionIndex> index;
  index->SetInputData(take);
  index->Update();
  if (index->GetOutput()->GetNumberOfPoints() == 0)
  {
    error = "no motion index (no built-in body map fits the take)";
    return false;
  }
  vtkNew<vtkMocapIndexStrip> strip;
  strip->SetInputConnection(index->GetOutputPort());
  strip->SetRowHeight(8);
  strip->Update();
  const std::string temporary = path + ".part";
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputData(strip->GetOutput());
  writer->SetFileName(temporary.c_str());
  writer->Write();
  if (writer->GetErrorCode() != 0 || std::rename(temporary.c_str(), path.c_str()) != 0)
  {
    std::remove(temporary.c_str());
    error = "cannot write " + path;
    return false;
  }
  return true;
}
} // namespace

int main(int argc, char** argv)
{
  vtkMultiProcessController* controller = vtkMocapBatch::InitializeMPI(&argc, &argv);
  const int rank = controller->GetLocalProcessId();

  CLI::App cli("The take database: a folder of takes with their features, queries, a "
               "motion-similarity search and batch work (serial, threads or MPI).",
    "mocap-db");
  cli.require_subcommand(1);
  std::string dbPath, file, name, output, expression, frames, action, outdir, body;
  std::vector<std::string> files, names, tags;
  bool json = false, deep = false, removeTags = false, bruteForce = false, stats = false;
  bool noResume = false;
  int results = 10, threads = 1, jobs = 0;
  double band = 0.1;
  mocap::app::ReadOptions readOptions;

  auto* create = cli.add_subcommand("create", "make an empty database folder");
  create->add_option("DB", dbPath, "the database folder to make")->required();

  auto* add = cli.add_subcommand("add", "add takes from files or folders (recursively)");
  add->add_option("DB", dbPath, "the database folder (made when missing)")->required();
  add->add_option("FILE", files, "take files or folders")->required();
  add->add_option("--tag", tags, "tag every added take");
  add->add_option("--file-units", readOptions.FileUnits, "the length unit of BVH files");
  add->add_flag("--stats", stats, "print where the time went (reading sources, database)");
  add->add_option("-j,--jobs", jobs,
       "processes preparing takes (default 0: one per core; 1 under mpirun)")
    ->check(CLI::Range(0, 1024));

  auto* list = cli.add_subcommand("list", "list the takes");
  list->add_option("DB", dbPath, "the database folder")->required();
  list->add_flag("--json", json, "a JSON array, one object per take");

  auto* query = cli.add_subcommand("query", "the takes that satisfy an expression");
  query->add_option("DB", dbPath, "the database folder")->required();
  query->add_option("EXPR", expression,
         "e.g. \"duration > 10 and frame_rate >= 100 and RightKnee.max > 60 and tag = gait\"")
    ->required();
  query->add_flag("--json", json, "a JSON array, one object per take");
  query->add_flag("--stats", stats, "print the time to read the catalog and to select");

  auto* extract = cli.add_subcommand("extract", "write a take to a file of any writable format");
  extract->add_option("DB", dbPath, "the database folder")->required();
  extract->add_option("NAME", name, "the take")->required();
  extract->add_option("OUT", output, "the file to write (.h5, .c3d, .trc, .csv)")->required();

  auto* remove = cli.add_subcommand("remove", "remove takes (no other take is rewritten)");
  remove->add_option("DB", dbPath, "the database folder")->required();
  remove->add_option("NAME", names, "the takes")->required();

  auto* tag = cli.add_subcommand("tag", "add tags to a take (or remove them with --remove)");
  tag->add_option("DB", dbPath, "the database folder")->required();
  tag->add_option("NAME", name, "the take")->required();
  tag->add_option("TAG", tags, "tags")->required();
  tag->add_flag("--remove", removeTags, "remove the tags instead");

  auto* check = cli.add_subcommand("check", "verify every take's checksums (exit 1 on damage)");
  check->add_option("DB", dbPath, "the database folder")->required();
  check->add_flag("--deep", deep, "also read every take in full");

  auto* similar = cli.add_subcommand("similar", "the takes whose motion is closest to a clip");
  similar->add_option("DB", dbPath, "the database folder")->required();
  similar->add_option("FILE", file, "the clip's take file")->required();
  similar->add_option("--frames", frames, "A:B, the clip's frames (0-based, inclusive)");
  similar->add_option("--results", results, "takes to rank (default 10, 0 all)")
    ->check(CLI::Range(0, 1 << 30));
  similar->add_option("--band", band, "DTW band, a fraction of the clip (default 0.1)")
    ->check(CLI::Range(0.0, 1.0));
  similar->add_option("--where", expression, "search only the takes matching this query");
  similar->add_flag("--brute-force", bruteForce, "no pruning (for comparison; same results)");
  similar->add_flag("--stats", stats, "print how many candidates were pruned and the time");
  similar->add_flag("--json", json, "a ranked JSON array");
  similar->add_option("--take", readOptions.TakeName, "the take in a file of several");

  auto* batch = cli.add_subcommand("batch",
    "run an action over every take (of a database, a folder or a file); the same command "
    "under mpirun -np N shares the takes out over the ranks");
  batch->add_option("SOURCE", dbPath, "a database folder, a folder of take files, or a file")
    ->required();
  batch->add_option("ACTION", action,
         "index, features, fill (gaps filled, as .h5), figure (mocap-figure's PNG), "
         "convert:EXT (h5, c3d, trc, csv, bvh)")
    ->required();
  batch->add_option("OUTDIR", outdir, "where the outputs go")->required();
  batch->add_option("--threads", threads, "threads per process (default 1)")
    ->check(CLI::Range(1, 1024));
  batch->add_option("--where", expression, "only the database's takes matching this query");
  batch->add_flag("--no-resume", noResume, "redo takes an earlier run finished");

  const int status = mocap::app::Run(cli, argc, argv, [&] {
    std::string error;
    if (create->parsed())
    {
      if (!mocap::db::Database::Create(dbPath, error))
      {
        throw InputError(error);
      }
      std::cout << "created " << dbPath << "\n";
    }
    else if (add->parsed())
    {
      if (!mocap::db::Database::Exists(dbPath) && !mocap::db::Database::Create(dbPath, error))
      {
        throw InputError(error);
      }
      mocap::db::Database db;
      OpenOrThrow(db, dbPath);
      if (!db.Lock(error))
      {
        throw InputError(error);
      }
      std::size_t added = 0, failed = 0, skipped = 0;
      using Clock = std::chrono::steady_clock;
      double readSeconds = 0, databaseSeconds = 0;
      const auto addStart = Clock::now();
      auto since = [](Clock::time_point t) {
        return std::chrono::duration<double>(Clock::now() - t).count();
      };
      std::vector<mocap::dbapp::AddUnit> units;
      for (const std::string& argument : files)
      {
        std::error_code ec;
        if (!fs::exists(argument, ec))
        {
          std::cerr << "mocap-db: " << argument << ": no such file or folder\n";
          ++failed;
          continue;
        }
        for (const std::string& path : TakeFiles(argument))
        {
          for (const std::string& takeName : TakesInFile(path))
          {
            units.push_back({ path, takeName,
              takeName.empty() ? "" : fs::path(path).stem().string() + "-" + takeName });
          }
        }
      }
      // Forking under MPI is unsafe: there the ranks are the parallelism (batch).
      if (jobs == 0)
      {
        jobs = controller->IsA("vtkMPIController")
          ? 1
          : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
      }
      mocap::dbapp::PrepareTakes(db, units, readOptions, jobs,
        [&](std::size_t i, mocap::dbapp::AddResult& r) {
          readSeconds += r.ReadSeconds;
          databaseSeconds += r.DatabaseSeconds;
          const std::string& path = units[i].Path;
          std::string addedName, existing;
          if (r.Kind == mocap::dbapp::AddResult::Prepared)
          {
            const auto t0 = Clock::now();
            const bool stored = db.Register(r.Take, units[i].Requested, addedName, existing, error);
            databaseSeconds += since(t0);
            if (!stored)
            {
              r.Kind = mocap::dbapp::AddResult::Failed;
              r.Message = path + ": " + error;
            }
          }
          else if (r.Kind == mocap::dbapp::AddResult::Existing)
          {
            existing = r.Message;
          }
          if (r.Kind == mocap::dbapp::AddResult::Failed)
          {
            std::cerr << "mocap-db: " << r.Message << " (skipped)\n";
            ++failed;
          }
          else if (!existing.empty())
          {
            std::cout << "skipped " << path << ": already in the database as " << existing
                      << "\n";
            ++skipped;
          }
          else
          {
            if (!tags.empty() && !db.Tag(addedName, tags, false, error))
            {
              throw InputError(error);
            }
            ++added;
            std::cout << "added " << addedName << " from " << path << "\n";
          }
        });
      auto t0 = Clock::now();
      if (!db.Commit(error))
      {
        throw InputError(error + " (nothing was added)");
      }
      db.Unlock();
      const double commitSeconds = since(t0);
      if (stats)
      {
        std::cerr << "add: " << since(addStart) << " s: reading the sources " << readSeconds
                  << " s, database (checksums, features, take files) " << databaseSeconds
                  << " s, catalog commit " << commitSeconds << " s\n";
      }
      std::cout << added << " added, " << skipped << " already there, " << failed
                << " failed\n";
      if (failed > 0)
      {
        throw InputError(std::to_string(failed) + " file(s) could not be added (see above)");
      }
    }
    else if (list->parsed() || query->parsed())
    {
      // The query index first (no catalog to decode); the catalog when the index is not the
      // current catalog's.
      const auto t0 = std::chrono::steady_clock::now();
      const std::clock_t c0 = std::clock();
      std::vector<mocap::db::IndexedTake> indexed;
      bool used = false;
      if (!mocap::db::SelectFromIndex(dbPath, list->parsed() ? "" : expression, indexed, used,
                                      error, &mocap::db::IsQueryField))
      {
        throw UsageError(error);
      }
      if (used)
      {
        if (stats)
        {
          std::cerr << "query: query index read and select "
                    << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0)
                         .count()
                    << " s (CPU " << static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC
                    << " s), " << indexed.size() << " matched\n";
        }
        if (json)
        {
          std::cout << mocap::db::IndexedTakesToJSON(indexed) << "\n";
        }
        else
        {
          std::vector<mocap::db::TakeRecord> rows(indexed.size());
          std::vector<const mocap::db::TakeRecord*> pointers;
          for (std::size_t i = 0; i < indexed.size(); ++i)
          {
            rows[i].Name = indexed[i].Name;
            rows[i].Format = indexed[i].Format;
            rows[i].Tags = indexed[i].Tags;
            rows[i].Features.Frames = indexed[i].Frames;
            rows[i].Features.FrameRate = indexed[i].FrameRate;
            rows[i].Features.Duration = indexed[i].Duration;
            pointers.push_back(&rows[i]);
          }
          PrintTable(pointers);
        }
        return;
      }
      mocap::db::Database db;
      OpenOrThrow(db, dbPath);
      const auto t1 = std::chrono::steady_clock::now();
      std::vector<const mocap::db::TakeRecord*> found;
      if (!db.Select(list->parsed() ? "" : expression, found, error))
      {
        throw UsageError(error);
      }
      const auto t2 = std::chrono::steady_clock::now();
      if (stats)
      {
        std::cerr << "query: " << db.Takes().size() << " takes; catalog read "
                  << std::chrono::duration<double>(t1 - t0).count() << " s, select "
                  << std::chrono::duration<double>(t2 - t1).count() << " s, " << found.size()
                  << " matched\n";
      }
      if (json)
      {
        std::cout << mocap::db::RecordsToJSON(found, 1) << "\n";
      }
      else
      {
        PrintTable(found);
      }
    }
    else if (extract->parsed())
    {
      mocap::db::Database db;
      OpenOrThrow(db, dbPath);
      const mocap::db::TakeRecord* record = db.Find(name);
      if (!record)
      {
        throw InputError(dbPath + ": no take named '" + name + "'");
      }
      std::error_code ec;
      if (fs::exists(output, ec) &&
        (fs::equivalent(output, db.TakeFile(*record), ec) ||
          fs::equivalent(output, fs::path(dbPath) / mocap::db::CatalogFile, ec)))
      {
        throw UsageError("OUT is a file of the database; refusing to overwrite it");
      }
      mocap::app::LoadedTake loaded;
      loaded.Take = vtkSmartPointer<vtkPolyData>::New();
      loaded.Analog = vtkSmartPointer<vtkTable>::New();
      loaded.Format = record->Format;
      if (!db.Extract(name, loaded.Take, loaded.Analog, error))
      {
        throw InputError(error);
      }
      if (loaded.Analog->GetNumberOfColumns() == 0)
      {
        loaded.Analog = nullptr;
      }
      if (!mocap::app::WriteTake(loaded, output, error))
      {
        throw InputError(error);
      }
      std::cout << "wrote " << output << "\n";
    }
    else if (remove->parsed() || tag->parsed())
    {
      mocap::db::Database db;
      OpenOrThrow(db, dbPath);
      if (!db.Lock(error))
      {
        throw InputError(error);
      }
      if (remove->parsed())
      {
        for (const std::string& n : names)
        {
          if (!db.Remove(n, error))
          {
            throw InputError(error + " (nothing was removed)");
          }
        }
      }
      else if (!db.Tag(name, tags, removeTags, error))
      {
        throw InputError(error);
      }
      if (!db.Commit(error))
      {
        throw InputError(error);
      }
      if (remove->parsed())
      {
        for (const std::string& n : names)
        {
          std::cout << "removed " << n << "\n";
        }
      }
    }
    else if (check->parsed())
    {
      mocap::db::Database db;
      OpenOrThrow(db, dbPath);
      std::vector<std::string> damaged, notes;
      db.Check(deep, damaged, notes, error);
      for (const std::string& n : notes)
      {
        std::cout << "note: " << n << "\n";
      }
      for (const std::string& d : damaged)
      {
        std::cout << "damaged: " << d << "\n";
      }
      std::cout << db.Takes().size() - damaged.size() << " of " << db.Takes().size()
                << " takes intact\n";
      if (!damaged.empty())
      {
        std::string list;
        for (const std::string& d : damaged)
        {
          list += (list.empty() ? "" : ", ") + d.substr(0, d.find(": "));
        }
        throw InputError(dbPath + ": " + std::to_string(damaged.size()) +
          " damaged take(s): " + list);
      }
    }
    else if (similar->parsed())
    {
      long long first = 0, last = -1;
      if (!frames.empty() && !ParseFrames(frames, first, last))
      {
        throw UsageError("--frames must be A:B (e.g. 120:480), not '" + frames + "'");
      }
      mocap::db::Database db;
      OpenOrThrow(db, dbPath);
      std::vector<const mocap::db::TakeRecord*> candidates;
      if (!db.Select(expression, candidates, error))
      {
        throw UsageError(error);
      }
      mocap::app::LoadedTake loaded;
      if (!mocap::app::ReadTake(file, readOptions, loaded, error))
      {
        throw InputError(error);
      }
      std::vector<float> series;
      std::size_t rows = 0;
      if (!mocap::db::ComputeQuerySeries(loaded.Take, first, last, series, rows, error))
      {
        throw InputError(file + ": " + error);
      }
      mocap::db::SearchOptions options;
      options.Band = band;
      options.Results = static_cast<std::size_t>(results);
      options.Prune = !bruteForce;
      mocap::db::SearchStatistics statistics;
      std::vector<mocap::db::SimilarMatch> matches;
      const auto start = std::chrono::steady_clock::now();
      if (!db.Similar(series, rows, options, &candidates, matches, &statistics, error))
      {
        throw InputError(error);
      }
      const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (json)
      {
        nlohmann::json out = nlohmann::json::array();
        for (const auto& m : matches)
        {
          out.push_back({ { "name", m.Take->Name }, { "first_frame", m.FirstFrame },
            { "last_frame", m.LastFrame }, { "distance", m.Distance } });
        }
        std::cout << out.dump(1, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
      }
      else
      {
        int place = 0;
        for (const auto& m : matches)
        {
          std::printf("%3d  %-32s frames %lld:%lld  distance %.4g\n", ++place,
            m.Take->Name.c_str(), m.FirstFrame, m.LastFrame, m.Distance);
        }
      }
      if (stats)
      {
        std::cerr << "similar: " << statistics.Windows << " windows, "
                  << statistics.PrunedByKim << " pruned by LB_Kim, " << statistics.PrunedByKeogh
                  << " by LB_Keogh, " << statistics.Abandoned << " DTW abandoned, "
                  << statistics.Computed << " computed; " << seconds << " s\n";
      }
    }
    else if (batch->parsed())
    {
      std::string kind = action, extension;
      if (action.rfind("convert:", 0) == 0)
      {
        kind = "convert";
        extension = action.substr(8);
        const auto writable = mocap::app::WritableExtensions();
        if (std::find(writable.begin(), writable.end(), extension) == writable.end())
        {
          throw UsageError("convert:" + extension + ": not a writable format");
        }
      }
      else if (action != "index" && action != "features" && action != "figure" &&
        action != "fill")
      {
        throw UsageError(
          "ACTION must be index, features, fill, figure or convert:EXT, not '" + action + "'");
      }
      mocap::db::Database db;
      std::vector<BatchSource> sources;
      if (mocap::db::Database::Exists(dbPath))
      {
        OpenOrThrow(db, dbPath);
        std::vector<const mocap::db::TakeRecord*> selected;
        if (!db.Select(expression, selected, error))
        {
          throw UsageError(error);
        }
        for (const auto* r : selected)
        {
          sources.push_back(BatchSource{ r->Name, "", r });
        }
      }
      else
      {
        std::error_code ec;
        if (!fs::exists(dbPath, ec))
        {
          throw InputError(dbPath + ": no such database, folder or file");
        }
        if (!expression.empty())
        {
          throw UsageError("--where needs a database; " + dbPath + " is not one");
        }
        std::set<std::string> used;
        for (const std::string& path : TakeFiles(dbPath))
        {
          std::string base = fs::path(path).stem().string(), n = base;
          for (int k = 2; used.count(n); ++k)
          {
            n = base + "-" + std::to_string(k);
          }
          used.insert(n);
          sources.push_back(BatchSource{ n, path, nullptr });
        }
      }
      vtkNew<vtkMocapBatch> runner;
      runner->SetController(controller);
      runner->SetOutputDirectory(outdir.c_str());
      runner->SetThreads(threads);
      runner->SetResume(!noResume);
      for (const BatchSource& s : sources)
      {
        std::error_code ec;
        const std::uint64_t size = s.Record
          ? s.Record->SourceSize
          : static_cast<std::uint64_t>(fs::file_size(s.File, ec));
        std::string checksum = s.Record ? s.Record->TakeSHA256 : std::string();
        if (!s.Record)
        {
          const auto stamp = fs::last_write_time(s.File, ec).time_since_epoch().count();
          checksum = std::to_string(size) + "-" + std::to_string(stamp);
        }
        runner->AddItem(s.Name, size, checksum + " " + action);
      }
      runner->SetAction([&](int i, std::string& out, std::string& err) {
        const BatchSource& s = sources[static_cast<std::size_t>(i)];
        if (kind == "figure")
        {
          out = mocap::batch::SafeFileName(s.Name) + ".png";
          const std::string log =
            (fs::path(outdir) / ".done" / (mocap::batch::SafeFileName(s.Name) + ".log")).string();
          if (!s.Record)
          {
            return FigureOf(s.File, (fs::path(outdir) / out).string(), log, err);
          }
          // The figure is titled with its input's file name: give it the take's name (a hard
          // link to the immutable take file, where the folders share a file system).
          const std::string named =
            (fs::path(outdir) / ".done" / (mocap::batch::SafeFileName(s.Name) + ".h5")).string();
          std::error_code ec;
          fs::remove(named, ec);
          const bool linked = ::link(db.TakeFile(*s.Record).c_str(), named.c_str()) == 0;
          const bool ok = FigureOf(linked ? named : db.TakeFile(*s.Record),
            (fs::path(outdir) / out).string(), log, err);
          if (linked)
          {
            fs::remove(named, ec);
          }
          return ok;
        }
        mocap::app::LoadedTake loaded;
        if (!LoadForBatch(db, s, loaded, err))
        {
          return false;
        }
        const std::string safe = mocap::batch::SafeFileName(s.Name);
        if (kind == "index")
        {
          out = safe + ".png";
          return IndexPicture(loaded.Take, (fs::path(outdir) / out).string(), err);
        }
        if (kind == "features")
        {
          mocap::db::TakeRecord record;
          std::vector<float> series;
          std::size_t rows = 0;
          if (!mocap::db::ComputeFeatures(loaded.Take, record.Features, series, rows, err))
          {
            return false;
          }
          record.Name = s.Name;
          record.Format = loaded.Format;
          record.Source = s.Record ? s.Record->Source : s.File;
          record.Id = s.Record ? s.Record->Id : "";
          out = safe + ".json";
          const std::string text = mocap::db::RecordsToJSON({ &record }, 1) + "\n";
          const std::string path = (fs::path(outdir) / out).string();
          const std::string temporary = path + ".part";
          FILE* f = std::fopen(temporary.c_str(), "wb");
          const bool ok = f && std::fwrite(text.data(), 1, text.size(), f) == text.size();
          if (f)
          {
            std::fclose(f);
          }
          if (!ok || std::rename(temporary.c_str(), path.c_str()) != 0)
          {
            std::remove(temporary.c_str());
            err = "cannot write " + path;
            return false;
          }
          return true;
        }
        if (kind == "fill")
        {
          // vtkMocapGapFill's defaults (Auto method, seed 1: the same take fills the same way).
          vtkNew<vtkMocapGapFill> fill;
          fill->SetInputData(loaded.Take);
          mocap::app::ClearVTKError();
          fill->Update();
          vtkPolyData* filled = fill->GetOutput();
          if (!filled || filled->GetNumberOfPoints() != loaded.Take->GetNumberOfPoints())
          {
            err = "gap fill failed: " + mocap::app::LastVTKError();
            return false;
          }
          mocap::app::LoadedTake result = loaded;
          result.Take = vtkSmartPointer<vtkPolyData>::New();
          result.Take->ShallowCopy(filled);
          out = safe + ".h5";
          std::lock_guard<std::mutex> guard(HDF5Lock);
          return mocap::app::WriteTake(result, (fs::path(outdir) / out).string(), err);
        }
        out = safe + "." + extension;
        std::lock_guard<std::mutex> guard(HDF5Lock);
        return mocap::app::WriteTake(loaded, (fs::path(outdir) / out).string(), err);
      });
      const auto start = std::chrono::steady_clock::now();
      const int failures = runner->Run();
      const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (failures < 0)
      {
        throw InputError("cannot start the batch in " + outdir);
      }
      if (rank == 0)
      {
        for (int i = 0; i < runner->GetNumberOfItems(); ++i)
        {
          if (runner->GetStatus(i) == "failed")
          {
            std::cerr << "mocap-db: " << sources[static_cast<std::size_t>(i)].Name << ": "
                      << runner->GetMessage(i) << "\n";
          }
        }
        std::cerr << "batch: " << sources.size() << " takes on "
                  << controller->GetNumberOfProcesses() << " rank(s) x " << threads
                  << " thread(s) in " << seconds << " s; report " << outdir << "/batch.json\n";
        if (failures > 0)
        {
          throw InputError(std::to_string(failures) + " take(s) failed (see " + outdir +
            "/batch.json)");
        }
      }
    }
  });
  vtkMocapBatch::FinalizeMPI();
  return status;
}
