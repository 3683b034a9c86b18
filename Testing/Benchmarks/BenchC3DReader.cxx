// vtkMocapC3DReader against a bare decode loop on the same file, in the same run.
//
//   BenchC3DReader --generate BIG.c3d [SOURCE.c3d]   make the one-hour 100 Hz take (360000
//       frames) by repeating the frames of a real Vicon file (default: the corpus's
//       ezc3d-testFiles/Vicon.c3d, 51 markers) and writing it with vtkMocapC3DWriter
//   BenchC3DReader --read-once BIG.c3d               read it once with vtkMocapC3DReader and
//       print the size of the take's arrays (run under /usr/bin/time -v for peak memory)
//   MOCAP_C3D_BENCH_FILE=BIG.c3d BenchC3DReader      Google Benchmark: BareDecode vs Reader
//
// Commands and latest figures: Testing/Benchmarks/C3D.md.
#include "MocapC3DFile.h"
#include "MocapTakeArrays.h"
#include "vtkMocapC3DReader.h"
#include "vtkMocapC3DWriter.h"
#include "vtkMocapTake.h"

#include "vtkDataArray.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkUnsignedCharArray.h"

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace
{
std::string BenchFile()
{
  const char* f = std::getenv("MOCAP_C3D_BENCH_FILE");
  return f ? f : "";
}

int Generate(const std::string& out, std::string source)
{
  if (source.empty())
  {
    const char* dir = std::getenv("MOCAP_DATA_DIR");
    source = std::string(dir ? dir : "/work/shared/data") + "/ezc3d-testFiles/Vicon.c3d";
  }
  vtkNew<vtkMocapC3DReader> reader;
  reader->SetFileName(source.c_str());
  reader->ReadAnalogOff();
  reader->Update();
  vtkPolyData* src = reader->GetOutput();
  const int J = vtkMocapTake::GetNumberOfJoints(src);
  const vtkIdType F0 = vtkMocapTake::GetNumberOfFrames(src);
  if (J == 0 || F0 == 0)
  {
    std::cerr << source << ": nothing to repeat\n";
    return 1;
  }
  const double rate = vtkMocapTake::GetFrameRate(src);
  const vtkIdType F = static_cast<vtkIdType>(3600 * rate); // one hour
  vtkNew<vtkPolyData> take;
  take->ShallowCopy(src);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(F * J);
  vtkNew<vtkUnsignedCharArray> valid;
  valid->SetName(mocap::arrays::Valid);
  valid->SetNumberOfValues(F * J);
  auto* srcValid = vtkUnsignedCharArray::SafeDownCast(
    src->GetPointData()->GetArray(mocap::arrays::Valid));
  auto* srcResidual = src->GetPointData()->GetArray(mocap::arrays::Residual);
  vtkSmartPointer<vtkDataArray> residual;
  residual.TakeReference(srcResidual->NewInstance());
  residual->SetName(mocap::arrays::Residual);
  residual->SetNumberOfTuples(F * J);
  for (vtkIdType f = 0; f < F; ++f)
  {
    for (int j = 0; j < J; ++j)
    {
      const vtkIdType from = (f % F0) * J + j;
      const vtkIdType to = f * J + j;
      points->SetPoint(to, src->GetPoint(from));
      valid->SetValue(to, srcValid->GetValue(from));
      residual->SetTuple1(to, srcResidual->GetTuple1(from));
    }
  }
  take->SetPoints(points);
  take->GetPointData()->Initialize();
  take->GetPointData()->AddArray(valid);
  take->GetPointData()->AddArray(residual);
  vtkNew<vtkMocapC3DWriter> writer;
  writer->SetFileName(out.c_str());
  writer->SetInputData(take);
  if (!writer->Write())
  {
    return 1;
  }
  std::cout << out << ": " << F << " frames x " << J << " markers at " << rate << " Hz\n";
  return 0;
}

std::size_t TakeArrayBytes(vtkPolyData* take)
{
  std::size_t bytes = take->GetPoints()->GetData()->GetActualMemorySize() * 1024;
  for (int i = 0; i < take->GetPointData()->GetNumberOfArrays(); ++i)
  {
    bytes += take->GetPointData()->GetAbstractArray(i)->GetActualMemorySize() * 1024;
  }
  return bytes;
}

int ReadOnce(const std::string& path)
{
  vtkNew<vtkMocapC3DReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkPolyData* take = reader->GetOutput();
  std::cout << path << ": " << vtkMocapTake::GetNumberOfFrames(take) << " frames, take arrays "
            << TakeArrayBytes(take) / 1.0e6 << " MB\n";
  return vtkMocapTake::GetNumberOfFrames(take) > 0 ? 0 : 1;
}

// The bare loop: read the data section in 4 MB pieces and turn each point's three floats into
// doubles, nothing else (no validity, no residuals, no VTK).
void BareDecode(benchmark::State& state)
{
  const std::string path = BenchFile();
  std::ifstream probe(path, std::ios::binary);
  std::vector<std::uint8_t> prefix(mocap::c3d::MaxPrefixBytes);
  probe.read(reinterpret_cast<char*>(prefix.data()), prefix.size());
  prefix.resize(static_cast<std::size_t>(probe.gcount()));
  probe.clear();
  probe.seekg(0, std::ios::end);
  const std::uint64_t size = static_cast<std::uint64_t>(probe.tellg());
  mocap::c3d::File file;
  mocap::c3d::Layout layout;
  std::string error;
  std::vector<std::string> warnings;
  if (!mocap::c3d::ParseHeaderAndParameters(prefix.data(), prefix.size(), file, error, warnings) ||
    !mocap::c3d::ComputeLayout(file, size, layout, error, warnings) || !layout.IsFloat)
  {
    state.SkipWithError(("cannot use " + path + ": " + error).c_str());
    return;
  }
  for (auto _ : state)
  {
    std::vector<double> xyz(layout.Frames * layout.Points * 3);
    std::ifstream in(path, std::ios::binary);
    in.seekg(static_cast<std::streamoff>(layout.DataOffset));
    const std::size_t chunk = (4u << 20) / layout.FrameBytes;
    std::vector<std::uint8_t> buffer(chunk * layout.FrameBytes);
    double* out = xyz.data();
    for (std::size_t f = 0; f < layout.Frames; f += chunk)
    {
      const std::size_t n = std::min(chunk, layout.Frames - f);
      in.read(reinterpret_cast<char*>(buffer.data()), n * layout.FrameBytes);
      for (std::size_t k = 0; k < n; ++k)
      {
        const std::uint8_t* p = buffer.data() + k * layout.FrameBytes;
        for (std::size_t j = 0; j < layout.Points; ++j, p += 16)
        {
          float v[3];
          std::memcpy(v, p, 12);
          *out++ = v[0];
          *out++ = v[1];
          *out++ = v[2];
        }
      }
    }
    benchmark::DoNotOptimize(xyz.data());
    benchmark::ClobberMemory();
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) *
    static_cast<int64_t>(layout.Frames * layout.FrameBytes));
}
BENCHMARK(BareDecode)->Unit(benchmark::kMillisecond)->MinTime(3.0);

void Reader(benchmark::State& state)
{
  const std::string path = BenchFile();
  for (auto _ : state)
  {
    vtkNew<vtkMocapC3DReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    if (vtkMocapTake::GetNumberOfFrames(reader->GetOutput()) == 0)
    {
      state.SkipWithError(("cannot read " + path).c_str());
      return;
    }
    benchmark::DoNotOptimize(reader->GetOutput()->GetPoints());
  }
}
BENCHMARK(Reader)->Unit(benchmark::kMillisecond)->MinTime(3.0);
} // namespace

// The take's shape (vtkMocapTake's keys) from the header and parameters, against Reader's whole
// read (which is what finding out the frame count cost before the readers published it).
void UpdateInformation(benchmark::State& state)
{
  for (auto _ : state)
  {
    vtkNew<vtkMocapC3DReader> reader;
    reader->SetFileName(BenchFile().c_str());
    reader->UpdateInformation();
    benchmark::DoNotOptimize(
      reader->GetOutputInformation(0)->Get(vtkMocapTake::NUMBER_OF_FRAMES()));
  }
}
BENCHMARK(UpdateInformation)->Unit(benchmark::kMicrosecond);

int main(int argc, char** argv)
{
  if (argc >= 3 && std::string(argv[1]) == "--generate")
  {
    return Generate(argv[2], argc >= 4 ? argv[3] : "");
  }
  if (argc >= 3 && std::string(argv[1]) == "--read-once")
  {
    return ReadOnce(argv[2]);
  }
  if (BenchFile().empty())
  {
    std::cerr << "set MOCAP_C3D_BENCH_FILE to a file made with --generate\n";
    return 2;
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
