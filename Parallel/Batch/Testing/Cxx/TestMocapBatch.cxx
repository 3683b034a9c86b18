#include "MocapBatchPlan.h"
#include "MocapTestSupport.h"
#include "vtkMocapBatch.h"

#include "vtkDummyController.h"
#include "vtkNew.h"

#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace
{
std::string Slurp(const fs::path& path)
{
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Items a..e; the action writes "<name>.txt" holding the name, and fails on "c".
int RunOnce(const std::string& outdir, int threads, bool resume, std::atomic<int>* calls)
{
  vtkNew<vtkDummyController> controller;
  vtkNew<vtkMocapBatch> batch;
  batch->SetController(controller);
  batch->SetOutputDirectory(outdir.c_str());
  batch->SetThreads(threads);
  batch->SetResume(resume);
  batch->SetVerbose(false);
  const std::vector<std::string> names = { "a", "b", "c", "d", "e" };
  for (const auto& n : names)
  {
    batch->AddItem(n, n[0], "sum-" + n);
  }
  batch->SetAction([&](int i, std::string& output, std::string& error) {
    ++*calls;
    const std::string& n = names[static_cast<std::size_t>(i)];
    if (n == "c")
    {
      error = "c cannot be done";
      return false;
    }
    output = n + ".txt";
    std::ofstream(fs::path(outdir) / output) << n;
    return true;
  });
  return batch->Run();
}
} // namespace

TEST(MocapBatch, AssignBySizeIsLargestFirstToTheLeastLoadedRank)
{
  // 5 -> 0, 4 -> 1, 3 -> 1 (7), 3 -> 0 (8), 2 -> 1 (9), 2 -> 0 (10), 1 -> 1 (10).
  EXPECT_EQ(mocap::batch::AssignBySize({ 5, 4, 3, 3, 2, 2, 1 }, 2),
    (std::vector<int>{ 0, 1, 1, 0, 1, 0, 1 }));
  EXPECT_EQ(mocap::batch::AssignBySize({ 1, 1, 1 }, 1), (std::vector<int>{ 0, 0, 0 }));
  EXPECT_EQ(mocap::batch::AssignBySize({ 9, 1 }, 4), (std::vector<int>{ 0, 1 }));
}

TEST(MocapBatch, SafeFileNames)
{
  EXPECT_EQ(mocap::batch::SafeFileName("walk 01/a"), "walk_01_a");
  EXPECT_EQ(mocap::batch::SafeFileName(".."), "_..");
  EXPECT_EQ(mocap::batch::SafeFileName(""), "_");
}

TEST(MocapBatch, AFailureIsReportedAndTheOthersGoOnThenAResumeSkipsTheFinished)
{
  const std::string outdir = mocap::testing::TemporaryFile("batch");
  std::atomic<int> calls{ 0 };
  EXPECT_EQ(RunOnce(outdir, 1, true, &calls), 1);
  EXPECT_EQ(calls, 5);
  const std::string report = Slurp(fs::path(outdir) / "batch.json");
  EXPECT_NE(report.find("\"c cannot be done\""), std::string::npos) << report;
  EXPECT_EQ(Slurp(fs::path(outdir) / "e.txt"), "e");
  calls = 0;
  EXPECT_EQ(RunOnce(outdir, 1, true, &calls), 1);
  EXPECT_EQ(calls, 1); // only the failed one again
  EXPECT_NE(Slurp(fs::path(outdir) / "batch.json").find("\"skipped\""), std::string::npos);
  calls = 0;
  EXPECT_EQ(RunOnce(outdir, 1, false, &calls), 1);
  EXPECT_EQ(calls, 5);
  // A finished item whose output went missing is redone.
  fs::remove(fs::path(outdir) / "d.txt");
  calls = 0;
  EXPECT_EQ(RunOnce(outdir, 1, true, &calls), 1);
  EXPECT_EQ(calls, 2);
}

TEST(MocapBatch, ThreadsGiveTheSameReport)
{
  const std::string one = mocap::testing::TemporaryFile("one");
  const std::string three = mocap::testing::TemporaryFile("three");
  std::atomic<int> calls{ 0 };
  RunOnce(one, 1, false, &calls);
  RunOnce(three, 3, false, &calls);
  EXPECT_EQ(Slurp(fs::path(one) / "batch.json"), Slurp(fs::path(three) / "batch.json"));
  EXPECT_EQ(Slurp(fs::path(three) / "b.txt"), "b");
}
