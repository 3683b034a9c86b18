// The take file (.h5) against the BVH text it came from, in one run (HDF5Schema.md,
// "Performance"): for each way of storing the take, the file size, the write time and the
// read time (vtkMocapHDF5Reader::Update, a new reader each time), with the time to parse the
// BVH (vtkMocapBVHReader::Update) measured between the reads; medians of RUNS runs, wall and
// CPU (the machine is shared: CPU time is the steadier figure). Every stored take is read
// back and compared with the BVH take bit for bit (points, every point-data and field-data
// array), so a variant that lost anything fails the benchmark. VARIANTS "default" measures only
// the writer's default storage; THREADS (0: all cores) is given to both readers alike.
//   BenchHDF5Take BIG.bvh OUTDIR [RUNS=5] [VARIANTS=all|default] [THREADS=0]
#include "vtkMocapBVHReader.h"
#include "vtkMocapHDF5Reader.h"
#include "vtkMocapHDF5Writer.h"

#include "MocapParallel.h"
#include "MocapSampleArrays.h"

#include "vtkAbstractArray.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <string>
#include <vector>

namespace
{
struct Times
{
  double Wall = 0;
  double Cpu = 0;
};

double CpuNow()
{
  timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

template <typename F>
Times Time(F&& f)
{
  const auto w0 = std::chrono::steady_clock::now();
  const double c0 = CpuNow();
  f();
  Times t;
  t.Cpu = CpuNow() - c0;
  t.Wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
  return t;
}

double Median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

int Threads = 0; // both readers' NumberOfThreads

vtkSmartPointer<vtkPolyData> ReadBVH(const std::string& file)
{
  vtkNew<vtkMocapBVHReader> reader;
  reader->SetNumberOfThreads(Threads);
  reader->SetFileName(file.c_str());
  reader->Update();
  if (reader->GetErrorCode() != 0)
  {
    std::fprintf(stderr, "cannot read %s\n", file.c_str());
    std::exit(1);
  }
  return reader->GetOutput();
}

vtkSmartPointer<vtkPolyData> ReadH5(const std::string& file)
{
  vtkNew<vtkMocapHDF5Reader> reader;
  reader->SetNumberOfThreads(Threads);
  reader->SetFileName(file.c_str());
  reader->Update();
  if (reader->GetErrorCode() != 0)
  {
    std::fprintf(stderr, "cannot read %s\n", file.c_str());
    std::exit(1);
  }
  return reader->GetOutput();
}

bool SameArray(vtkAbstractArray* a, vtkAbstractArray* b)
{
  if (!a || !b || a->GetDataType() != b->GetDataType() ||
    a->GetNumberOfValues() != b->GetNumberOfValues() ||
    a->GetNumberOfComponents() != b->GetNumberOfComponents() ||
    std::string(a->GetName() ? a->GetName() : "") != (b->GetName() ? b->GetName() : ""))
  {
    return false;
  }
  if (auto* sa = vtkStringArray::SafeDownCast(a))
  {
    auto* sb = vtkStringArray::SafeDownCast(b);
    for (vtkIdType i = 0; i < sa->GetNumberOfValues(); ++i)
    {
      if (sa->GetValue(i) != sb->GetValue(i))
      {
        return false;
      }
    }
    return true;
  }
  const auto bytes = static_cast<std::size_t>(a->GetNumberOfValues()) * a->GetDataTypeSize();
  return bytes == 0 || std::memcmp(a->GetVoidPointer(0), b->GetVoidPointer(0), bytes) == 0;
}

bool SameTake(vtkPolyData* a, vtkPolyData* b)
{
  if (!SameArray(a->GetPoints()->GetData(), b->GetPoints()->GetData()))
  {
    return false;
  }
  for (vtkFieldData* fa : { static_cast<vtkFieldData*>(a->GetPointData()), a->GetFieldData() })
  {
    vtkFieldData* fb = fa == a->GetFieldData() ? b->GetFieldData()
                                               : static_cast<vtkFieldData*>(b->GetPointData());
    if (fa->GetNumberOfArrays() != fb->GetNumberOfArrays())
    {
      return false;
    }
    for (int i = 0; i < fa->GetNumberOfArrays(); ++i)
    {
      if (!SameArray(fa->GetAbstractArray(i), fb->GetAbstractArray(i)))
      {
        return false;
      }
    }
  }
  return true;
}

// One row of the table: `read` and the BVH reader timed alternately, `runs` times each, their
// medians and ratios after `label` and the row's other `columns`.
template <typename F>
void PrintAgainstBVH(const char* label, const char* columns, F&& read, const std::string& bvh,
  int runs)
{
  std::vector<double> readWall, readCpu, bvhWall, bvhCpu;
  for (int r = 0; r < runs; ++r)
  {
    const Times h = Time(read);
    const Times b = Time([&] { ReadBVH(bvh); });
    readWall.push_back(h.Wall);
    readCpu.push_back(h.Cpu);
    bvhWall.push_back(b.Wall);
    bvhCpu.push_back(b.Cpu);
  }
  const double rw = Median(readWall), rc = Median(readCpu);
  const double bw = Median(bvhWall), bc = Median(bvhCpu);
  std::printf("| %s | %s | %.3f | %.3f | %.3f | %.3f | %.2fx | %.2fx |\n", label, columns, rw, rc,
    bw, bc, bw / rw, bc / rc);
  std::fflush(stdout);
}

struct Variant
{
  const char* Label;
  int Compact;
  int Level;
  int DecimalLevel;
  int ChunkFrames;
};

// An array shaped as `like`, allocated as the readers allocate (huge pages above a few MiB),
// every byte written once on the readers' threads, then freed.
template <class ArrayT>
void AllocateAndFillLike(vtkDataArray* like)
{
  vtkNew<ArrayT> array;
  mocap::AllocateSamples(array, like->GetNumberOfComponents(), like->GetNumberOfTuples());
  auto* memory = static_cast<unsigned char*>(array->GetVoidPointer(0));
  const std::size_t size = static_cast<std::size_t>(array->GetNumberOfValues()) * sizeof(
    typename ArrayT::ValueType);
  mocap::ParallelRanges(size, Threads,
    [&](int, std::size_t begin, std::size_t end) { std::memset(memory + begin, 1, end - begin); });
}

// The least any reader of this take does: allocate its arrays and write every value once. No
// file is read and no number computed, so no layout can read the take faster than this on
// this machine.
void AllocateAndFill(vtkPolyData* take)
{
  auto fill = [](vtkDataArray* like) {
    if (like->GetDataType() == VTK_UNSIGNED_CHAR)
    {
      AllocateAndFillLike<vtkUnsignedCharArray>(like);
    }
    else
    {
      AllocateAndFillLike<vtkDoubleArray>(like);
    }
  };
  fill(take->GetPoints()->GetData());
  for (int i = 0; i < take->GetPointData()->GetNumberOfArrays(); ++i)
  {
    fill(take->GetPointData()->GetArray(i));
  }
  if (vtkDataArray* motion = take->GetFieldData()->GetArray("BVH:Motion"))
  {
    fill(motion);
  }
}
} // namespace

int main(int argc, char* argv[])
{
  if (argc < 3)
  {
    std::fprintf(
      stderr, "usage: BenchHDF5Take BIG.bvh OUTDIR [RUNS=5] [VARIANTS=all|default] [THREADS=0]\n");
    return 2;
  }
  const std::string bvh = argv[1];
  const std::string outdir = argv[2];
  const int runs = argc > 3 ? std::max(1, std::atoi(argv[3])) : 5;
  const bool all = argc <= 4 || std::string(argv[4]) != "default";
  Threads = argc > 5 ? std::max(0, std::atoi(argv[5])) : 0;
  std::filesystem::create_directories(outdir);
  const auto bvhSize = std::filesystem::file_size(bvh);
  vtkSmartPointer<vtkPolyData> take = ReadBVH(bvh);

  const Variant variants[] = {
    { "1.0 layout (Compact 0), deflate 4, 1024 frames/chunk", 0, 4, 0, 1024 },
    { "1.2 compact, decimals undeflated, 1024 frames/chunk (default)", 1, 4, 0, 1024 },
    { "1.2 compact, decimals undeflated, 4096 frames/chunk", 1, 4, 0, 4096 },
    { "1.2 compact, decimals deflate 1, 1024 frames/chunk", 1, 4, 1, 1024 },
    { "1.2 compact, decimals deflate 4, 1024 frames/chunk (the default before 2026-12-24)", 1,
      4, 4, 1024 },
    { "1.2 compact, decimals deflate 9, 1024 frames/chunk", 1, 4, 9, 1024 },
    { "nothing deflated (level 0: 1.0 layout, points stored), 1024 frames/chunk", 1, 0, 0,
      1024 },
  };
  std::printf("BVH %s: %.1f MB, %d runs each, readers' NumberOfThreads %d\n", bvh.c_str(),
    bvhSize / 1e6, runs, Threads);
  std::printf("| storage | file MB | size / BVH | write s (wall) | read s (wall) | read s (CPU) "
              "| BVH parse s (wall) | BVH parse s (CPU) | BVH / read (wall) | BVH / read (CPU) "
              "|\n|---|---|---|---|---|---|---|---|---|---|\n");
  for (const Variant& v : variants)
  {
    if (!all && (v.Compact != 1 || v.Level != 4 || v.DecimalLevel != 0 || v.ChunkFrames != 1024))
    {
      continue;
    }
    const std::string file = outdir + "/bench-" + std::to_string(v.Compact) + "-" +
      std::to_string(v.Level) + "-" + std::to_string(v.DecimalLevel) + "-" +
      std::to_string(v.ChunkFrames) + ".h5";
    std::vector<double> write;
    for (int r = 0; r < std::min(runs, 3); ++r)
    {
      vtkNew<vtkMocapHDF5Writer> writer;
      writer->SetInputData(take);
      writer->SetFileName(file.c_str());
      writer->SetCompact(v.Compact);
      writer->SetCompressionLevel(v.Level);
      writer->SetDecimalCompressionLevel(v.DecimalLevel);
      writer->SetChunkFrames(v.ChunkFrames);
      write.push_back(Time([&] { writer->Write(); }).Wall);
      if (writer->GetErrorCode() != 0)
      {
        std::fprintf(stderr, "cannot write %s\n", file.c_str());
        return 1;
      }
    }
    if (!SameTake(take, ReadH5(file)))
    {
      std::fprintf(stderr, "%s: the take read back differs from the BVH take\n", v.Label);
      return 1;
    }
    const double size = static_cast<double>(std::filesystem::file_size(file));
    char columns[128];
    std::snprintf(columns, sizeof columns, "%.1f | %.3f | %.2f", size / 1e6, size / bvhSize,
      Median(write));
    PrintAgainstBVH(v.Label, columns, [&] { ReadH5(file); }, bvh, runs);
  }
  PrintAgainstBVH("floor: allocate and write the take's arrays, read nothing", " | |",
    [&] { AllocateAndFill(take); }, bvh, runs);
  return 0;
}
