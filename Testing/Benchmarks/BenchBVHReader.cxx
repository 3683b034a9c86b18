// BVH reading, piece by piece, against a bare baseline measured in the same run: parsing the
// motion numbers alone with std::from_chars (one thread). The file is MOCAP_BENCH_BVH (see
// Testing/Benchmarks/BVH.md for the 100,000-frame file), else Data/01_01.bvh.
#include "MocapBVHKinematics.h"
#include "MocapBVHParser.h"
#include "MocapMappedFile.h"
#include "vtkMocapBVHReader.h"
#include "vtkMocapTake.h"

#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkPolyData.h"

#include <benchmark/benchmark.h>

#include <charconv>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

namespace
{
std::string BenchFile()
{
  const char* file = std::getenv("MOCAP_BENCH_BVH");
  return file ? file : std::string(MOCAP_SOURCE_DIR) + "/Data/01_01.bvh";
}

struct Loaded
{
  mocap::MappedFile File;
  mocap::bvh::Document Doc;
  Loaded()
  {
    std::string error;
    if (!this->File.Open(BenchFile(), error) ||
      !mocap::bvh::ParseStructure(this->File.Data(), this->File.Size(), this->Doc, error))
    {
      throw std::runtime_error(BenchFile() + ": " + error);
    }
  }
};

Loaded& Input()
{
  static Loaded loaded;
  return loaded;
}

// The baseline: every number of the motion section with std::from_chars, nothing else.
void BM_FromCharsBaseline(benchmark::State& state)
{
  Loaded& in = Input();
  const char* begin = in.File.Data() + in.Doc.Rows.front();
  const char* end = in.File.Data() + in.File.Size();
  for (auto _ : state)
  {
    double sum = 0;
    const char* p = begin;
    while (p < end)
    {
      while (p < end && (*p == ' ' || *p == '\t' || *p == '\r' || *p == '\n'))
      {
        ++p;
      }
      double v = 0;
      const auto r = std::from_chars(p, end, v);
      sum += v;
      p = r.ptr == p ? p + 1 : r.ptr;
    }
    benchmark::DoNotOptimize(sum);
  }
  state.SetBytesProcessed(state.iterations() * (end - begin));
}

void BM_ParseStructure(benchmark::State& state)
{
  Loaded& in = Input();
  for (auto _ : state)
  {
    mocap::bvh::Document doc;
    std::string error;
    benchmark::DoNotOptimize(
      mocap::bvh::ParseStructure(in.File.Data(), in.File.Size(), doc, error));
  }
}

void BM_ParseMotion(benchmark::State& state)
{
  Loaded& in = Input();
  std::vector<double> motion(in.Doc.Frames() * in.Doc.ChannelCount);
  for (auto _ : state)
  {
    std::string error;
    benchmark::DoNotOptimize(mocap::bvh::ParseMotion(in.File.Data(), in.File.Size(), in.Doc,
      motion.data(), static_cast<int>(state.range(0)), error));
  }
}

void BM_ForwardKinematics(benchmark::State& state)
{
  Loaded& in = Input();
  std::vector<double> motion(in.Doc.Frames() * in.Doc.ChannelCount);
  std::string error;
  mocap::bvh::ParseMotion(in.File.Data(), in.File.Size(), in.Doc, motion.data(), 2, error);
  std::vector<double> positions(in.Doc.Frames() * in.Doc.Joints.size() * 3);
  std::vector<double> orientations(in.Doc.Frames() * in.Doc.Joints.size() * 4);
  for (auto _ : state)
  {
    mocap::bvh::ForwardKinematics(in.Doc, motion.data(), in.Doc.Frames(), 1.0,
      positions.data(), orientations.data(), static_cast<int>(state.range(0)));
    benchmark::DoNotOptimize(positions.data());
  }
}

void BM_Reader(benchmark::State& state)
{
  for (auto _ : state)
  {
    vtkNew<vtkMocapBVHReader> reader;
    reader->SetFileName(BenchFile().c_str());
    reader->SetNumberOfThreads(static_cast<int>(state.range(0)));
    reader->Update();
    benchmark::DoNotOptimize(reader->GetOutput()->GetNumberOfPoints());
  }
}
} // namespace

// What a pipeline asking for information first pays: the take's shape (vtkMocapTake's keys)
// from the hierarchy and the MOTION header, against BM_Reader's whole read (which is what
// finding out the frame count cost before the readers published it).
void BM_UpdateInformation(benchmark::State& state)
{
  for (auto _ : state)
  {
    vtkNew<vtkMocapBVHReader> reader;
    reader->SetFileName(BenchFile().c_str());
    reader->UpdateInformation();
    benchmark::DoNotOptimize(
      reader->GetOutputInformation(0)->Get(vtkMocapTake::NUMBER_OF_FRAMES()));
  }
}

BENCHMARK(BM_UpdateInformation)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_FromCharsBaseline)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ParseStructure)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ParseMotion)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ForwardKinematics)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Reader)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
