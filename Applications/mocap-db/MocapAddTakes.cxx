#include "MocapAddTakes.h"

#include "MocapApplication.h"
#include "MocapAtomicFile.h"
#include "MocapBatchPlan.h"

#include "vtkPolyData.h"
#include "vtkTable.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <map>

#include <fcntl.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

namespace mocap
{
namespace dbapp
{
namespace
{
using Clock = std::chrono::steady_clock;
using nlohmann::json;

double Since(Clock::time_point t)
{
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// The work of one unit. `hashes` keeps each file's checksum for its other takes.
AddResult PrepareOne(const db::Database& db, const AddUnit& unit,
  const app::ReadOptions& readOptions, std::map<std::string, std::string>& hashes)
{
  AddResult result;
  std::string error;
  auto t0 = Clock::now();
  auto hash = hashes.find(unit.Path);
  if (hash == hashes.end())
  {
    std::string sha;
    if (!db::FileSHA256(unit.Path, sha, error))
    {
      result.Message = error;
      result.DatabaseSeconds = Since(t0);
      return result;
    }
    hash = hashes.emplace(unit.Path, sha).first;
  }
  result.Message = db.FindSource(hash->second, unit.Requested);
  result.DatabaseSeconds = Since(t0);
  if (!result.Message.empty())
  {
    result.Kind = AddResult::Existing;
    return result;
  }
  app::ReadOptions options = readOptions;
  options.TakeName = unit.TakeName;
  app::LoadedTake loaded;
  app::ClearVTKError();
  t0 = Clock::now();
  const bool read = app::ReadTake(unit.Path, options, loaded, error);
  result.ReadSeconds = Since(t0);
  if (!read)
  {
    result.Message = error;
    return result;
  }
  t0 = Clock::now();
  const bool prepared = db.Prepare(
    loaded.Take, loaded.Analog, unit.Path, loaded.Format, hash->second, result.Take, error);
  result.DatabaseSeconds += Since(t0);
  if (!prepared)
  {
    result.Message = unit.Path + ": " + error;
    return result;
  }
  result.Kind = AddResult::Prepared;
  return result;
}

// Results cross the pipe as length-prefixed MessagePack (the prepared take's own bytes inside).
std::string Encode(std::size_t index, const AddResult& r)
{
  const std::string take = r.Kind == AddResult::Prepared ? PreparedTakeToBytes(r.Take) : "";
  const json j = { { "index", index }, { "kind", static_cast<int>(r.Kind) },
    { "message", r.Message }, { "read", r.ReadSeconds }, { "database", r.DatabaseSeconds },
    { "take", json::binary(std::vector<std::uint8_t>(take.begin(), take.end())) } };
  const std::vector<std::uint8_t> body = json::to_msgpack(j);
  const std::uint64_t size = body.size();
  std::string message(reinterpret_cast<const char*>(&size), sizeof size);
  message.append(body.begin(), body.end());
  return message;
}

bool Decode(const std::string& body, std::size_t units, std::size_t& index, AddResult& r,
  std::string& error)
{
  try
  {
    const json j = json::from_msgpack(body);
    index = j.at("index").get<std::size_t>();
    const int kind = j.at("kind").get<int>();
    if (index >= units || kind < AddResult::Prepared || kind > AddResult::Failed)
    {
      error = "a worker's result is out of range";
      return false;
    }
    r.Kind = static_cast<AddResult::Outcome>(kind);
    r.Message = j.at("message").get<std::string>();
    r.ReadSeconds = j.at("read").get<double>();
    r.DatabaseSeconds = j.at("database").get<double>();
    const auto& take = j.at("take").get_binary();
    return r.Kind != AddResult::Prepared ||
      db::PreparedTakeFromBytes(std::string(take.begin(), take.end()), r.Take, error);
  }
  catch (const json::exception& e)
  {
    error = std::string("a worker's result is malformed (") + e.what() + ")";
    return false;
  }
}

struct Worker
{
  pid_t Pid = -1;
  int Pipe = -1;
  std::string Buffer;
  std::vector<std::size_t> Units;
};

std::string HowItEnded(int status)
{
  if (WIFSIGNALED(status))
  {
    return std::string("was killed by signal ") + std::to_string(WTERMSIG(status)) + " (" +
      strsignal(WTERMSIG(status)) + ")";
  }
  return "ended with status " + std::to_string(WEXITSTATUS(status)) + " before it";
}
} // namespace

void PrepareTakes(const db::Database& db, const std::vector<AddUnit>& units,
  const app::ReadOptions& options, int jobs,
  const std::function<void(std::size_t, AddResult&)>& done)
{
  std::map<std::string, std::string> hashes;
  // Work goes out by file (a file's takes share its checksum), largest files first.
  std::vector<std::string> paths;
  std::map<std::string, std::size_t> pathIndex;
  std::vector<std::uint64_t> sizes;
  for (const AddUnit& unit : units)
  {
    if (pathIndex.emplace(unit.Path, paths.size()).second)
    {
      paths.push_back(unit.Path);
      std::error_code ec;
      const auto size = std::filesystem::file_size(unit.Path, ec);
      sizes.push_back(ec ? 0 : size);
    }
  }
  jobs = std::max(1, std::min<int>(jobs, static_cast<int>(paths.size())));
  if (jobs == 1)
  {
    for (std::size_t i = 0; i < units.size(); ++i)
    {
      AddResult r = PrepareOne(db, units[i], options, hashes);
      done(i, r);
    }
    return;
  }

  const std::vector<int> owner = batch::AssignBySize(sizes, jobs);
  std::vector<Worker> workers(static_cast<std::size_t>(jobs));
  for (std::size_t i = 0; i < units.size(); ++i)
  {
    workers[static_cast<std::size_t>(owner[pathIndex[units[i].Path]])].Units.push_back(i);
  }
  const pid_t parent = ::getpid();
  for (Worker& w : workers)
  {
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0)
    {
      break; // this worker's units are reported below as never prepared
    }
    std::fflush(nullptr);
    const pid_t pid = ::fork();
    if (pid == 0)
    {
      ::close(fds[0]);
      // A worker ends with the process that holds the lock (kill -9 included), so that no
      // worker writes into the database after its writer is gone.
      ::prctl(PR_SET_PDEATHSIG, SIGKILL);
      if (::getppid() != parent)
      {
        ::_exit(1);
      }
      for (const Worker& other : workers)
      {
        if (other.Pipe >= 0)
        {
          ::close(other.Pipe);
        }
      }
      for (std::size_t i : w.Units)
      {
        const std::string message = Encode(i, PrepareOne(db, units[i], options, hashes));
        std::string error;
        if (!WriteAll(fds[1], message.data(), message.size(), error))
        {
          ::_exit(1);
        }
      }
      ::close(fds[1]);
      // Skip the parent's atexit handlers and static destructors (VTK, HDF5, MPI).
      ::_exit(0);
    }
    ::close(fds[1]);
    if (pid < 0)
    {
      ::close(fds[0]);
      break;
    }
    w.Pid = pid;
    w.Pipe = fds[0];
  }

  std::map<std::size_t, AddResult> ready;
  std::size_t next = 0;
  auto handOver = [&] {
    for (auto it = ready.find(next); it != ready.end(); it = ready.find(++next))
    {
      done(next, it->second);
      ready.erase(it);
    }
  };
  std::vector<pollfd> polls;
  for (;;)
  {
    polls.clear();
    for (const Worker& w : workers)
    {
      if (w.Pipe >= 0)
      {
        polls.push_back({ w.Pipe, POLLIN, 0 });
      }
    }
    if (polls.empty())
    {
      break;
    }
    if (::poll(polls.data(), polls.size(), -1) < 0 && errno != EINTR)
    {
      break;
    }
    for (Worker& w : workers)
    {
      const auto p = std::find_if(
        polls.begin(), polls.end(), [&](const pollfd& q) { return q.fd == w.Pipe; });
      if (w.Pipe < 0 || p == polls.end() || p->revents == 0)
      {
        continue;
      }
      char chunk[1 << 16];
      const ssize_t n = ::read(w.Pipe, chunk, sizeof chunk);
      if (n < 0 && errno == EINTR)
      {
        continue;
      }
      if (n <= 0)
      {
        ::close(w.Pipe);
        w.Pipe = -1;
        continue;
      }
      w.Buffer.append(chunk, static_cast<std::size_t>(n));
      std::uint64_t size = 0;
      while (w.Buffer.size() >= sizeof size &&
        (std::memcpy(&size, w.Buffer.data(), sizeof size),
          w.Buffer.size() - sizeof size >= size))
      {
        std::size_t index = 0;
        AddResult r;
        std::string error;
        if (Decode(w.Buffer.substr(sizeof size, size), units.size(), index, r, error))
        {
          ready[index] = std::move(r);
        }
        else
        {
          // Cannot happen short of a bug; the unit it was for is reported below as lost.
          std::cerr << "mocap-db: " << error << "\n";
        }
        w.Buffer.erase(0, sizeof size + size);
      }
    }
    handOver();
  }
  // What no worker delivered: the worker died (its status says how) or could not start.
  std::map<std::size_t, std::string> lost;
  for (Worker& w : workers)
  {
    int status = 0;
    const bool waited = w.Pid > 0 && ::waitpid(w.Pid, &status, 0) == w.Pid;
    for (std::size_t i : w.Units)
    {
      lost[i] = waited ? "the worker preparing it " + HowItEnded(status)
                       : std::string("no worker could be started for it");
    }
  }
  for (std::size_t i = next; i < units.size(); ++i)
  {
    if (!ready.count(i))
    {
      AddResult r;
      r.Message = units[i].Path + ": " + lost[i];
      ready[i] = std::move(r);
    }
  }
  handOver();
}
} // namespace dbapp
} // namespace mocap
