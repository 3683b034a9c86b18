#include "vtkMocapBatch.h"

#include "MocapAtomicFile.h"
#include "MocapBatchPlan.h"

#include "vtkCommunicator.h"
#include "vtkDummyController.h"
#include "vtkMPICommunicator.h"
#include "vtkMPIController.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"

#include <nlohmann/json.hpp>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <sstream>
#include <thread>

namespace fs = std::filesystem;

vtkStandardNewMacro(vtkMocapBatch);
vtkCxxSetObjectMacro(vtkMocapBatch, Controller, vtkMultiProcessController);

namespace
{
constexpr int ProgressTag = 31701;
constexpr int ResultSizeTag = 31702;
constexpr int ResultTag = 31703;

std::string OneLine(std::string s)
{
  for (char& c : s)
  {
    if (c == '\n' || c == '\t' || c == '\r')
    {
      c = ' ';
    }
  }
  return s;
}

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

bool ReadText(const std::string& path, std::string& text)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    return false;
  }
  std::ostringstream s;
  s << in.rdbuf();
  text = s.str();
  return true;
}

vtkSmartPointer<vtkMultiProcessController> OwnedController;
bool StartedMPI = false;
} // namespace

vtkMocapBatch::vtkMocapBatch() = default;

vtkMocapBatch::~vtkMocapBatch()
{
  this->SetController(nullptr);
  this->SetOutputDirectory(nullptr);
}

void vtkMocapBatch::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "OutputDirectory: " << (this->OutputDirectory ? this->OutputDirectory : "")
     << "\n";
  os << indent << "Threads: " << this->Threads << "\n";
  os << indent << "Resume: " << this->Resume << "\n";
  os << indent << "Verbose: " << this->Verbose << "\n";
  os << indent << "Items: " << this->Items.size() << "\n";
  os << indent << "Controller: " << (this->Controller ? this->Controller->GetClassName() : "")
     << "\n";
}

void vtkMocapBatch::AddItem(
  const std::string& name, std::uint64_t size, const std::string& checksum)
{
  this->Items.push_back(Item{ name, size, checksum });
}

void vtkMocapBatch::ClearItems()
{
  this->Items.clear();
  this->Results.clear();
}

std::string vtkMocapBatch::GetStatus(int i) const
{
  return i >= 0 && i < static_cast<int>(this->Results.size())
    ? this->Results[static_cast<std::size_t>(i)].Status
    : std::string();
}

std::string vtkMocapBatch::GetMessage(int i) const
{
  return i >= 0 && i < static_cast<int>(this->Results.size())
    ? this->Results[static_cast<std::size_t>(i)].Message
    : std::string();
}

vtkMultiProcessController* vtkMocapBatch::InitializeMPI(int* argc, char*** argv)
{
  if (OwnedController)
  {
    return OwnedController;
  }
  const bool launched = std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMIX_RANK") ||
    std::getenv("PMI_SIZE") || std::getenv("PMI_RANK");
  if (launched)
  {
    auto mpi = vtkSmartPointer<vtkMPIController>::New();
    mpi->Initialize(argc, argv);
    OwnedController = mpi;
    StartedMPI = true;
  }
  else
  {
    OwnedController = vtkSmartPointer<vtkDummyController>::New();
  }
  vtkMultiProcessController::SetGlobalController(OwnedController);
  return OwnedController;
}

void vtkMocapBatch::FinalizeMPI()
{
  if (OwnedController)
  {
    vtkMultiProcessController::SetGlobalController(nullptr);
    if (StartedMPI)
    {
      OwnedController->Finalize();
    }
    OwnedController = nullptr;
    StartedMPI = false;
  }
}

int vtkMocapBatch::Run()
{
  vtkMultiProcessController* controller = this->Controller;
  vtkSmartPointer<vtkMultiProcessController> serial;
  if (!controller)
  {
    controller = vtkMultiProcessController::GetGlobalController();
  }
  if (!controller)
  {
    serial = vtkSmartPointer<vtkDummyController>::New();
    controller = serial;
  }
  const int rank = controller->GetLocalProcessId();
  const int ranks = std::max(1, controller->GetNumberOfProcesses());
  const std::string outdir = this->OutputDirectory ? this->OutputDirectory : ".";
  const std::size_t n = this->Items.size();
  this->Results.assign(n, Result{});

  // Rank 0 makes the folders; everyone waits for it.
  int ready = 1;
  if (rank == 0)
  {
    std::error_code ec;
    fs::create_directories(fs::path(outdir) / ".done", ec);
    if (ec)
    {
      vtkErrorMacro("cannot make the output folder " << outdir << ": " << ec.message());
      ready = 0;
    }
  }
  if (ranks > 1)
  {
    controller->Broadcast(&ready, 1, 0);
  }
  if (!ready)
  {
    return -1;
  }

  std::vector<std::uint64_t> sizes(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    sizes[i] = this->Items[i].Size;
  }
  const std::vector<int> owner = mocap::batch::AssignBySize(sizes, ranks);
  std::vector<std::size_t> mine;
  for (std::size_t i = 0; i < n; ++i)
  {
    if (owner[i] == rank)
    {
      mine.push_back(i);
    }
  }

  std::mutex lock;
  std::size_t done = 0, failed = 0, skipped = 0;
  auto report = [&]() {
    if (rank == 0 && this->Verbose)
    {
      std::cerr << "batch: " << done << "/" << n << " done, " << failed << " failed, "
                << skipped << " skipped" << std::endl;
    }
  };
  auto count = [&](const Result& r) {
    ++done;
    failed += r.Status == "failed";
    skipped += r.Status == "skipped";
  };
  auto* mpi = vtkMPICommunicator::SafeDownCast(controller->GetCommunicator());
  // Rank 0 takes in the others' progress messages as they come.
  auto drain = [&](bool wait) {
    if (rank != 0 || ranks == 1)
    {
      return;
    }
    for (;;)
    {
      int flag = 0, source = 0;
      if (!wait && (!mpi || !mpi->Iprobe(vtkMultiProcessController::ANY_SOURCE, ProgressTag,
                               &flag, &source) ||
                     !flag))
      {
        return;
      }
      int message[2] = { 0, 0 };
      controller->Receive(message, 2, vtkMultiProcessController::ANY_SOURCE, ProgressTag);
      ++done;
      failed += message[0] == 2;
      skipped += message[0] == 1;
      report();
      if (wait)
      {
        return;
      }
    }
  };

  std::atomic<std::size_t> next{ 0 };
  auto worker = [&]() {
    for (;;)
    {
      const std::size_t k = next.fetch_add(1);
      if (k >= mine.size())
      {
        return;
      }
      const std::size_t i = mine[k];
      const Item& item = this->Items[i];
      Result result;
      const std::string marker =
        (fs::path(outdir) / ".done" / mocap::batch::SafeFileName(item.Name)).string();
      std::string previous;
      std::error_code ec;
      if (this->Resume && ReadText(marker, previous))
      {
        const std::size_t cut = previous.find('\n');
        const std::string checksum = previous.substr(0, cut);
        std::string output = cut == std::string::npos ? "" : previous.substr(cut + 1);
        while (!output.empty() && output.back() == '\n')
        {
          output.pop_back();
        }
        if (checksum == item.Checksum && !output.empty() &&
          fs::exists(fs::path(outdir) / output, ec))
        {
          result.Status = "skipped";
          result.Output = output;
          result.Message = "done by an earlier run";
        }
      }
      if (result.Status.empty())
      {
        std::string output, error;
        bool ok = false;
        try
        {
          ok = this->Work && this->Work(static_cast<int>(i), output, error);
          if (!this->Work)
          {
            error = "no action set";
          }
        }
        catch (const std::exception& e)
        {
          error = e.what();
        }
        if (ok)
        {
          std::string why;
          WriteText(marker, item.Checksum + "\n" + output + "\n", why);
          result.Status = "done";
          result.Output = output;
        }
        else
        {
          result.Status = "failed";
          result.Message = OneLine(error.empty() ? "failed" : error);
          fs::remove(marker, ec);
        }
      }
      std::lock_guard<std::mutex> guard(lock);
      this->Results[i] = result;
      if (rank == 0)
      {
        count(result);
        report();
      }
      else
      {
        int message[2] = { result.Status == "skipped" ? 1 : result.Status == "failed" ? 2 : 0,
          static_cast<int>(i) };
        controller->Send(message, 2, 0, ProgressTag);
      }
      if (rank == 0)
      {
        drain(false);
      }
    }
  };
  {
    std::vector<std::thread> threads;
    for (int t = 1; t < this->Threads; ++t)
    {
      threads.emplace_back(worker);
    }
    worker();
    for (auto& t : threads)
    {
      t.join();
    }
  }

  // Gather: every other rank sends its results to rank 0.
  if (ranks > 1)
  {
    if (rank == 0)
    {
      while (done < n)
      {
        drain(true);
      }
      for (int r = 1; r < ranks; ++r)
      {
        vtkIdType length = 0;
        controller->Receive(&length, 1, r, ResultSizeTag);
        std::string text(static_cast<std::size_t>(length), '\0');
        if (length > 0)
        {
          controller->Receive(&text[0], length, r, ResultTag);
        }
        std::istringstream lines(text);
        std::string line;
        while (std::getline(lines, line))
        {
          std::istringstream fields(line);
          std::string index;
          Result result;
          std::getline(fields, index, '\t');
          std::getline(fields, result.Status, '\t');
          std::getline(fields, result.Output, '\t');
          std::getline(fields, result.Message);
          const std::size_t i = std::stoul(index);
          if (i < n)
          {
            this->Results[i] = result;
          }
        }
      }
    }
    else
    {
      std::string text;
      for (std::size_t i : mine)
      {
        const Result& r = this->Results[i];
        text += std::to_string(i) + "\t" + r.Status + "\t" + OneLine(r.Output) + "\t" +
          OneLine(r.Message) + "\n";
      }
      vtkIdType length = static_cast<vtkIdType>(text.size());
      controller->Send(&length, 1, 0, ResultSizeTag);
      if (length > 0)
      {
        controller->Send(text.data(), length, 0, ResultTag);
      }
    }
  }

  int failures = 0;
  if (rank == 0)
  {
    nlohmann::json report = nlohmann::json::array();
    for (std::size_t i = 0; i < n; ++i)
    {
      const Result& r = this->Results[i];
      failures += r.Status == "failed";
      report.push_back({ { "name", this->Items[i].Name }, { "status", r.Status },
        { "output", r.Output }, { "message", r.Message } });
    }
    std::string error;
    if (!WriteText((fs::path(outdir) / "batch.json").string(),
          report.dump(1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n", error))
    {
      vtkErrorMacro(<< error);
    }
  }
  if (ranks > 1)
  {
    controller->Barrier();
  }
  return failures;
}
