// mocap-make-hostile OUTDIR [--big]: the hostile inputs of issue 8 and more of their kind, for
// every format the programs read, written into OUTDIR/<format>/<what-is-wrong>.<ext>. Each file
// is small (the 100 MB blank line of issue 8 item 15 is 8 MB here, 200 MB with --big); the
// list with what each file exercises is printed (and kept as OUTDIR/HOSTILE.txt). They serve
// the hostile-input tests (Testing/Hostile/RunHostile.py: every program must answer every file
// with exit 0 or 1 and a message naming it, in bounded time and memory) and seed the fuzzers
// (Testing/Fuzzing/run.sh). Documentation/DataSafety.md says what the programs guarantee.
#include "MocapAtomicFile.h"
#include "MocapC3DFile.h"
#include "MocapHDF5File.h"
#include "vtkMocapHDF5Writer.h"
#include "vtkMocapTake.h"

#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <hdf5.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <iterator>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <sys/stat.h>

namespace fs = std::filesystem;

namespace
{
std::string Out;
std::ostringstream Index;
int Failures = 0;

void Save(const std::string& relative, const std::string& bytes, const std::string& what)
{
  const fs::path path = fs::path(Out) / relative;
  fs::create_directories(path.parent_path());
  std::string error;
  if (!mocap::WriteStreamAtomically(
        path.string(),
        [&](std::ostream& out, std::string&) {
          out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
          return true;
        },
        error))
  {
    std::cerr << "mocap-make-hostile: " << path.string() << ": " << error << "\n";
    ++Failures;
    return;
  }
  Index << relative << "\t" << what << "\n";
}

// ---------------------------------------------------------------- BVH
const char* const BVHHierarchy = "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n"
                                 "  CHANNELS 6 Xposition Yposition Zposition Zrotation "
                                 "Xrotation Yrotation\n  JOINT Knee\n  {\n    OFFSET 0 -40 0\n"
                                 "    CHANNELS 3 Zrotation Xrotation Yrotation\n"
                                 "    End Site\n    {\n      OFFSET 0 -40 0\n    }\n  }\n}\n";

std::string BVH(const std::string& motionHeader, const std::string& rows)
{
  return std::string(BVHHierarchy) + "MOTION\n" + motionHeader + rows;
}

const char* const BVHRows = "0.5 90 0 0 0 0 0 0 0\n1 91 0 10 0 0 5 0 0\n";

void MakeBVH(std::size_t blankBytes)
{
  Save("bvh/valid-small.bvh", BVH("Frames: 2\nFrame Time: 0.01\n", BVHRows),
    "a valid two-frame take (the reference the others break)");
  Save("bvh/empty-frame-time.bvh", BVH("Frames: 2\nFrame Time:\n", BVHRows),
    "issue 8 item 8: empty Frame Time line (was read as the first motion value)");
  Save("bvh/frame-time-zero.bvh", BVH("Frames: 2\nFrame Time: 0\n", BVHRows),
    "frame time 0 (an infinite rate)");
  Save("bvh/frame-time-negative.bvh", BVH("Frames: 2\nFrame Time: -0.01\n", BVHRows),
    "negative frame time");
  Save("bvh/frame-time-nan.bvh", BVH("Frames: 2\nFrame Time: nan\n", BVHRows), "NaN frame time");
  Save("bvh/frames-2e19.bvh", BVH("Frames: 2e19\nFrame Time: 0.01\n", BVHRows),
    "issue 8 item 15: a frame count beyond 64 bits, written in E notation");
  Save("bvh/frames-18446744073709551616.bvh",
    BVH("Frames: 18446744073709551616\nFrame Time: 0.01\n", BVHRows), "2^64 frames declared");
  Save("bvh/frames-more-than-rows.bvh", BVH("Frames: 1000000000\nFrame Time: 0.01\n", BVHRows),
    "a billion frames declared, two present (no allocation by the declared count)");
  Save("bvh/frames-negative.bvh", BVH("Frames: -2\nFrame Time: 0.01\n", BVHRows),
    "negative frame count");
  Save("bvh/row-too-short.bvh", BVH("Frames: 2\nFrame Time: 0.01\n", "1 2 3\n1 2 3 4 5 6 7 8 9\n"),
    "a motion row with fewer values than channels");
  Save("bvh/value-not-a-number.bvh",
    BVH("Frames: 2\nFrame Time: 0.01\n", "0 0 0 0 0 0 0 0 zero\n0 0 0 0 0 0 0 0 0\n"),
    "a motion value that is not a number");
  Save("bvh/value-inf.bvh",
    BVH("Frames: 2\nFrame Time: 0.01\n", "0 0 0 0 0 0 0 0 inf\n0 0 0 0 0 0 0 0 1e999\n"),
    "infinite motion values");
  {
    std::string deep = "HIERARCHY\nROOT J0\n{\n  OFFSET 0 0 0\n  CHANNELS 3 Zrotation Xrotation "
                       "Yrotation\n";
    const int depth = 20000;
    for (int i = 1; i < depth; ++i)
    {
      deep += "JOINT J" + std::to_string(i) + "\n{\nOFFSET 0 1 0\nCHANNELS 0\n";
    }
    deep += "End Site\n{\nOFFSET 0 1 0\n}\n";
    for (int i = 0; i < depth; ++i)
    {
      deep += "}\n";
    }
    Save("bvh/nesting-20000.bvh", deep + "MOTION\nFrames: 1\nFrame Time: 0.01\n0 0 0\n",
      "20,000 nested joints (recursion depth)");
  }
  Save("bvh/channels-65535.bvh",
    "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 65535 Xposition\n}\nMOTION\nFrames: "
    "1\nFrame Time: 0.01\n0\n",
    "a channel count far beyond the names given");
  Save("bvh/truncated-hierarchy.bvh", std::string(BVHHierarchy).substr(0, 120),
    "cut inside the hierarchy");
  Save("bvh/no-motion.bvh", BVHHierarchy, "no MOTION section");
  Save("bvh/unbalanced-braces.bvh",
    "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 3 Zrotation Xrotation Yrotation\n"
    "}\n}\n}\nMOTION\nFrames: 1\nFrame Time: 0.01\n0 0 0\n",
    "closing braces without opening ones");
  Save("bvh/latin1-joint-name.bvh",
    BVH("Frames: 2\nFrame Time: 0.01\n", BVHRows).replace(
      std::string(BVHHierarchy).find("Knee"), 4, "Kn\xe9\xe9"),
    "issue 8 item 13: a joint name in Latin-1 (bytes that are not UTF-8)");
  Save("bvh/nul-bytes.bvh", std::string("HIERARCHY\0\0\0ROOT", 16) + std::string(64, '\0'),
    "NUL bytes");
  Save("bvh/empty.bvh", "", "an empty file");
  Save("bvh/long-blank-line.bvh",
    BVH("Frames: 2\nFrame Time: 0.01\n", std::string(blankBytes, ' ') + "\n" + BVHRows),
    "a blank line of many megabytes before the rows (memory bounded by the file)");
}

// ---------------------------------------------------------------- C3D
struct C3DSpec
{
  std::size_t Points = 2;
  std::size_t Frames = 4;
  std::size_t Channels = 0;
  std::size_t SamplesPerFrame = 0;
  float Scale = -0.1f;
};

// A float C3D built with the project's own encoder; `edit` changes the parameters before they
// are serialised, `patch` the bytes after.
std::string C3D(const C3DSpec& spec, const std::function<void(mocap::c3d::File&)>& edit = nullptr,
  const std::function<void(std::string&)>& patch = nullptr)
{
  using namespace mocap::c3d;
  File file;
  file.Head.PointCount = static_cast<std::uint16_t>(spec.Points);
  file.Head.AnalogPerFrame = static_cast<std::uint16_t>(spec.Channels * spec.SamplesPerFrame);
  file.Head.AnalogSamplesPerFrame = static_cast<std::uint16_t>(spec.SamplesPerFrame);
  file.Head.FirstFrame = 1;
  file.Head.LastFrame = static_cast<std::uint16_t>(spec.Frames);
  file.Head.Scale = spec.Scale;
  file.Head.FrameRate = 100.0f;
  file.Ensure("POINT", "USED").SetInt16({ static_cast<int>(spec.Points) });
  file.Ensure("POINT", "SCALE").SetFloat({ spec.Scale });
  file.Ensure("POINT", "RATE").SetFloat({ 100.0f });
  file.Ensure("POINT", "FRAMES").SetInt16({ static_cast<int>(spec.Frames) });
  file.Ensure("POINT", "DATA_START").SetInt16({ 0 });
  std::vector<std::string> labels;
  for (std::size_t p = 0; p < spec.Points; ++p)
  {
    labels.push_back("M" + std::to_string(p + 1));
  }
  if (!labels.empty())
  {
    file.Ensure("POINT", "LABELS").SetStrings(labels, 4);
  }
  file.Ensure("POINT", "UNITS").SetString("mm");
  file.Ensure("ANALOG", "USED").SetInt16({ static_cast<int>(spec.Channels) });
  file.Ensure("ANALOG", "RATE").SetFloat({ 100.0f * spec.SamplesPerFrame });
  if (spec.Channels > 0)
  {
    std::vector<std::string> names;
    for (std::size_t c = 0; c < spec.Channels; ++c)
    {
      names.push_back("A" + std::to_string(c + 1));
    }
    file.Ensure("ANALOG", "LABELS").SetStrings(names, 4);
    file.Ensure("ANALOG", "SCALE").SetFloat(std::vector<float>(spec.Channels, 1.0f));
    file.Ensure("ANALOG", "OFFSET").SetInt16(std::vector<int>(spec.Channels, 0));
    file.Ensure("ANALOG", "GEN_SCALE").SetFloat({ 1.0f });
  }
  if (edit)
  {
    edit(file);
  }
  std::vector<std::uint8_t> head;
  std::string error;
  if (!SerializeHeaderAndParameters(file, head, error))
  {
    std::cerr << "mocap-make-hostile: cannot serialise a C3D: " << error << "\n";
    ++Failures;
    return std::string();
  }
  std::string bytes(head.begin(), head.end());
  const std::size_t analog = spec.Channels * spec.SamplesPerFrame;
  std::vector<std::uint8_t> frame(4 * (4 * spec.Points + analog));
  std::vector<double> xyz(3 * spec.Points);
  std::vector<float> words(spec.Points, 0.0f);
  std::vector<float> values(analog);
  for (std::size_t f = 0; f < spec.Frames; ++f)
  {
    for (std::size_t p = 0; p < spec.Points; ++p)
    {
      xyz[3 * p] = 100.0 * p + f;
      xyz[3 * p + 1] = 200.0;
      xyz[3 * p + 2] = 1000.0 + f;
    }
    for (std::size_t i = 0; i < analog; ++i)
    {
      values[i] = static_cast<float>(0.5 * i - f);
    }
    EncodeFloatFrame(xyz.data(), words.data(), spec.Points, values.data(), analog, frame.data());
    bytes.append(reinterpret_cast<const char*>(frame.data()), frame.size());
  }
  bytes.resize((bytes.size() + BlockSize - 1) / BlockSize * BlockSize, '\0');
  if (patch)
  {
    patch(bytes);
  }
  return bytes;
}

void PutU16(std::string& bytes, std::size_t offset, std::uint16_t value)
{
  bytes[offset] = static_cast<char>(value & 0xFF);
  bytes[offset + 1] = static_cast<char>(value >> 8);
}

void MakeC3D()
{
  using mocap::c3d::File;
  Save("c3d/valid-small.c3d", C3D(C3DSpec()), "a valid float file, 2 markers x 4 frames");
  {
    C3DSpec spec;
    spec.Scale = 0.0f;
    Save("c3d/scale-zero.c3d", C3D(spec),
      "issue 8 item 9: POINT:SCALE 0 (neither integer nor float data)");
  }
  Save("c3d/data-start-in-parameters.c3d",
    C3D(C3DSpec(), nullptr, [](std::string& b) { PutU16(b, 16, 2); }),
    "issue 8 item 9: the header's DATA_START points into the parameter section");
  Save("c3d/data-start-beyond-end.c3d",
    C3D(C3DSpec(), nullptr, [](std::string& b) { PutU16(b, 16, 60000); }),
    "DATA_START beyond the end of the file");
  {
    C3DSpec spec;
    spec.Points = 0;
    spec.Frames = 50;
    spec.Channels = 4;
    spec.SamplesPerFrame = 10;
    Save("c3d/analog-only.c3d", C3D(spec),
      "issue 8 item 10: no 3-D points, 4 analog channels (frames come from the analog data)");
  }
  {
    C3DSpec spec;
    spec.Points = 0;
    spec.Frames = 1;
    spec.Channels = 2;
    spec.SamplesPerFrame = 1;
    Save("c3d/analog-used-65535.c3d", C3D(spec, [](File& f) {
      f.Find("ANALOG", "USED")->SetInt16({ -1 }); // 65535 as an unsigned 16-bit word
    }),
      "issue 8 item 14: ANALOG:USED 65535 in a small file (was quadratic: 93 s)");
    Save("c3d/analog-used-16384.c3d",
      C3D(spec, [](File& f) { f.Find("ANALOG", "USED")->SetInt16({ 16384 }); }),
      "ANALOG:USED 16384 in a small file");
  }
  Save("c3d/points-used-65535.c3d",
    C3D(C3DSpec(), [](File& f) { f.Find("POINT", "USED")->SetInt16({ -1 }); }),
    "POINT:USED 65535 with two markers' labels and data");
  Save("c3d/frames-declared-65535.c3d",
    C3D(C3DSpec(), nullptr, [](std::string& b) { PutU16(b, 8, 65535); }),
    "the header declares 65535 frames, four are present");
  Save("c3d/first-after-last.c3d",
    C3D(C3DSpec(), nullptr,
      [](std::string& b) {
        PutU16(b, 6, 10);
        PutU16(b, 8, 2);
      }),
    "first frame after the last");
  Save("c3d/rate-zero.c3d", C3D(C3DSpec(), [](File& f) {
    f.Find("POINT", "RATE")->SetFloat({ 0.0f });
    f.Head.FrameRate = 0.0f;
  }),
    "frame rate 0");
  Save("c3d/rate-nan.c3d", C3D(C3DSpec(), [](File& f) {
    f.Find("POINT", "RATE")->SetFloat({ std::numeric_limits<float>::quiet_NaN() });
    f.Head.FrameRate = std::numeric_limits<float>::quiet_NaN();
  }),
    "frame rate NaN");
  Save("c3d/parameter-block-255.c3d",
    C3D(C3DSpec(), nullptr, [](std::string& b) { b[0] = static_cast<char>(255); }),
    "the parameter section said to start at block 255 (beyond the file)");
  Save("c3d/parameter-count-255.c3d",
    C3D(C3DSpec(), nullptr, [](std::string& b) { b[512 + 2] = static_cast<char>(255); }),
    "the parameter section said to be 255 blocks long");
  Save("c3d/processor-unknown.c3d",
    C3D(C3DSpec(), nullptr, [](std::string& b) { b[512 + 3] = 99; }), "an unknown processor type");
  Save("c3d/parameter-offset-loop.c3d",
    C3D(C3DSpec(), nullptr,
      [](std::string& b) {
        // the first record's "next" offset set to 0 (points at itself)
        const std::size_t nameLength = static_cast<unsigned char>(b[512 + 4]) & 0x7F;
        b[512 + 4 + 2 + nameLength] = 0;
        b[512 + 4 + 2 + nameLength + 1] = 0;
      }),
    "a parameter record whose next-record offset is 0");
  {
    std::string cut = C3D(C3DSpec());
    Save("c3d/truncated-data.c3d", cut.substr(0, cut.size() - 512 + 16),
      "the data section cut short");
    Save("c3d/header-only.c3d", cut.substr(0, 512), "the header alone");
  }
  Save("c3d/not-c3d.c3d", "this is a text file, not C3D\n", "text with a .c3d name");
  Save("c3d/empty.c3d", "", "an empty file");
}

// ---------------------------------------------------------------- TRC
std::string TRC(const std::string& counts, const std::string& rows)
{
  return "PathFileType\t4\t(X/Y/Z)\thostile.trc\n"
         "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame"
         "\tOrigNumFrames\n" +
    counts +
    "\nFrame#\tTime\tRASI\t\t\tLASI\t\t\n\t\tX1\tY1\tZ1\tX2\tY2\tZ2\n\n" + rows;
}

const char* const TRCRows = "1\t0\t1\t2\t3\t4\t5\t6\n2\t0.01\t1.5\t2\t3\t4\t5\t6.5\n";

void MakeTRC(std::size_t blankBytes)
{
  Save("trc/valid-small.trc", TRC("100\t100\t2\t2\tmm\t100\t1\t2", TRCRows),
    "a valid two-marker, two-frame file");
  Save("trc/long-blank-line.trc",
    TRC("100\t100\t2\t2\tmm\t100\t1\t2", std::string(blankBytes, '\t') + "\n" + TRCRows),
    "issue 8 item 15: a blank line of tabs many megabytes long (was 22x its size in memory)");
  Save("trc/frames-2e19.trc", TRC("100\t100\t2e19\t2\tmm\t100\t1\t2e19", TRCRows),
    "issue 8 item 15: NumFrames 2e19 (was reported as 9000000000000000000)");
  Save("trc/markers-huge.trc", TRC("100\t100\t2\t4000000000\tmm\t100\t1\t2", TRCRows),
    "NumMarkers 4e9 with two marker columns");
  Save("trc/rate-zero.trc", TRC("0\t0\t2\t2\tmm\t0\t1\t2", TRCRows), "DataRate 0");
  Save("trc/units-megametres.trc", TRC("100\t100\t2\t2\tMm\t100\t1\t2", TRCRows),
    "issue 8 item 12: units Mm (megametres, not millimetres)");
  Save("trc/latin1-marker.trc",
    TRC("100\t100\t2\t2\tmm\t100\t1\t2", TRCRows).replace(
      TRC("100\t100\t2\t2\tmm\t100\t1\t2", TRCRows).find("LASI"), 4, "L\xc4SI"),
    "a marker name in Latin-1");
  Save("trc/value-inf.trc",
    TRC("100\t100\t2\t2\tmm\t100\t1\t2", "1\t0\tinf\t2\t3\t4\t5\t6\n2\t0.01\t1\t2\t3\t4\t5\t6\n"),
    "an infinite coordinate");
  Save("trc/header-only.trc", TRC("100\t100\t2\t2\tmm\t100\t1\t2", ""), "no rows");
  Save("trc/empty.trc", "", "an empty file");
}

// ---------------------------------------------------------------- sensor tables and .sto
void MakeTables(std::size_t blankBytes)
{
  const std::string head = "MocapSensorTable,1\nFrameRate,100\nUnits,mm\n";
  const std::string columns = "frame,time,s.x,s.y,s.z,s.qw,s.qx,s.qy,s.qz\n";
  const std::string rows = "0,0,1,2,3,1,0,0,0\n1,0.01,1,2,3,1,0,0,0\n";
  Save("csv/valid-small.csv", head + columns + rows, "a valid sensor table");
  Save("csv/frame-rate-zero.csv", "MocapSensorTable,1\nFrameRate,0\nUnits,mm\n" + columns + rows,
    "FrameRate 0");
  Save("csv/frame-rate-nan.csv",
    "MocapSensorTable,1\nFrameRate,nan\nUnits,mm\n" + columns + rows, "FrameRate NaN");
  Save("csv/units-unknown.csv", "MocapSensorTable,1\nFrameRate,100\nUnits,furlong\n" + columns +
      rows,
    "issue 8 item 12: an unknown length unit (for --units)");
  Save("csv/zero-quaternion.csv", head + columns + "0,0,1,2,3,0,0,0,0\n",
    "a zero quaternion");
  Save("csv/inf-value.csv", head + columns + "0,0,inf,2,3,1,0,0,0\n", "an infinite value");
  Save("csv/unclosed-quote.csv", head + "frame,time,\"s.x,s.y,s.z\n0,0,1,2,3\n",
    "a quote that never closes");
  Save("csv/time-decreasing.csv", head + columns + "0,1,1,2,3,1,0,0,0\n1,0,1,2,3,1,0,0,0\n",
    "times going backwards");
  {
    std::string many;
    for (int i = 0; i < 2000; ++i)
    {
      many += "Key" + std::to_string(i) + ",v\n";
    }
    Save("csv/header-lines-2000.csv", "MocapSensorTable,1\n" + many + columns + rows,
      "2,000 header lines (more than a sensor table allows)");
  }
  Save("csv/columns-only.csv", head + columns, "no rows");
  Save("csv/long-blank-line.csv", head + columns + std::string(blankBytes, ' ') + "\n" + rows,
    "a blank line of many megabytes");
  Save("csv/empty.csv", "", "an empty file");

  const std::string stoHead = "DataRate=100.000000\nDataType=Quaternion\nversion=3\n"
                              "OpenSimVersion=4.2\nendheader\n";
  Save("sto/valid-small.sto",
    stoHead + "time\tpelvis_imu\n0\t1,0,0,0\n0.01\t0.7071067811865476,0.7071067811865476,0,0\n",
    "a valid quaternion table");
  Save("sto/no-endheader.sto", "DataRate=100\nDataType=Quaternion\ntime\tpelvis_imu\n0\t1,0,0,0\n",
    "no endheader line");
  Save("sto/nrows-huge.sto",
    "DataRate=100\nDataType=Quaternion\nnRows=99999999999\nnColumns=2\nendheader\ntime\t"
    "pelvis_imu\n0\t1,0,0,0\n",
    "nRows 1e11 declared, one present");
  Save("sto/quaternion-three-values.sto", stoHead + "time\tpelvis_imu\n0\t1,0,0\n",
    "a quaternion cell with three values");
  Save("sto/units-unknown-vec3.sto",
    "DataRate=100\nDataType=Vec3\nversion=3\nendheader\ntime\tm1\n0\t1,2,3\n0.01\t1,2,3\n",
    "issue 8 item 12: Vec3 positions of unknown units (for --units m)");
  Save("sto/empty.sto", "", "an empty file");
}

// ---------------------------------------------------------------- HDF5
std::string WriteTakeFile(const std::string& relative, const char* takeName = "take")
{
  vtkNew<vtkPolyData> take;
  vtkMocapTake::Initialize(take, 3, 2, false);
  vtkMocapTake::SetJoint(take, 0, "root", -1);
  vtkMocapTake::SetJoint(take, 1, "child", 0);
  vtkMocapTake::SetFrameRate(take, 100.0);
  for (vtkIdType i = 0; i < 6; ++i)
  {
    take->GetPoints()->SetPoint(i, i, 2.0 * i, 3.0 * i);
  }
  const fs::path path = fs::path(Out) / relative;
  fs::create_directories(path.parent_path());
  vtkNew<vtkMocapHDF5Writer> writer;
  writer->SetInputData(take);
  writer->SetFileName(path.string().c_str());
  writer->SetTakeName(takeName);
  writer->SetModeToAddTake();
  if (writer->Write() != 1)
  {
    std::cerr << "mocap-make-hostile: cannot write " << path.string() << "\n";
    ++Failures;
  }
  return path.string();
}

// Open `path` for editing and run `edit` on the take group `/takes/take`.
void EditTakeFile(const std::string& path, const std::function<void(hid_t take)>& edit)
{
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  const hid_t take = H5Gopen2(file, "/takes/take", H5P_DEFAULT);
  if (file < 0 || take < 0)
  {
    std::cerr << "mocap-make-hostile: cannot edit " << path << "\n";
    ++Failures;
  }
  else
  {
    edit(take);
  }
  H5Gclose(take);
  H5Fclose(file);
}

void MakeHDF5()
{
  WriteTakeFile("h5/valid-small.h5");
  Index << "h5/valid-small.h5\ta valid take file, one take\n";
  WriteTakeFile("h5/multi-take.h5", "first");
  WriteTakeFile("h5/multi-take.h5", "second");
  WriteTakeFile("h5/multi-take.h5", "third");
  Index << "h5/multi-take.h5\tissue 8 item 15: three takes (mocap-info must list them)\n";

  // issue 8 item 5: external links (to another file's dataset, to a named pipe), a soft link
  // out of the take.
  WriteTakeFile("h5/external-target.h5");
  Index << "h5/external-target.h5\tthe file the external links below point into\n";
  const std::string external = WriteTakeFile("h5/external-link.h5");
  EditTakeFile(external, [](hid_t take) {
    H5Ldelete(take, "points", H5P_DEFAULT);
    H5Lcreate_external("external-target.h5", "/takes/take/points", take, "points",
      H5P_DEFAULT, H5P_DEFAULT);
  });
  Index << "h5/external-link.h5\tissue 8 item 5: the points are an external link into "
           "another file\n";
  const std::string fifo = (fs::path(Out) / "h5/pipe-target.h5").string();
  fs::remove(fifo);
  if (::mkfifo(fifo.c_str(), 0644) != 0)
  {
    std::cerr << "mocap-make-hostile: cannot make the named pipe " << fifo << "\n";
    ++Failures;
  }
  const std::string toPipe = WriteTakeFile("h5/external-link-to-pipe.h5");
  EditTakeFile(toPipe, [](hid_t take) {
    H5Ldelete(take, "points", H5P_DEFAULT);
    H5Lcreate_external(
      "pipe-target.h5", "/takes/take/points", take, "points", H5P_DEFAULT, H5P_DEFAULT);
  });
  Index << "h5/external-link-to-pipe.h5\tissue 8 item 5: an external link to a named pipe "
           "(hung the reader)\nh5/pipe-target.h5\ta named pipe\n";
  const std::string soft = WriteTakeFile("h5/soft-link-outside.h5");
  EditTakeFile(soft, [](hid_t take) {
    const hid_t file = H5Iget_file_id(take);
    H5Lmove(take, "points", file, "/stolen_points", H5P_DEFAULT, H5P_DEFAULT);
    H5Lcreate_soft("/stolen_points", take, "points", H5P_DEFAULT, H5P_DEFAULT);
    H5Fclose(file);
  });
  Index << "h5/soft-link-outside.h5\tissue 8 item 5: a soft link that leaves the take\n";
  const std::string dangling = WriteTakeFile("h5/soft-link-dangling.h5");
  EditTakeFile(dangling, [](hid_t take) {
    H5Ldelete(take, "points", H5P_DEFAULT);
    H5Lcreate_soft("/nowhere", take, "points", H5P_DEFAULT, H5P_DEFAULT);
  });
  Index << "h5/soft-link-dangling.h5\ta soft link to nothing\n";
  const std::string frames = WriteTakeFile("h5/frames-attribute-huge.h5");
  EditTakeFile(frames, [](hid_t take) {
    const long long huge = 1LL << 60;
    const hid_t a = H5Aopen(take, mocap::hdf5::schema::Frames, H5P_DEFAULT);
    H5Awrite(a, H5T_NATIVE_LLONG, &huge);
    H5Aclose(a);
  });
  Index << "h5/frames-attribute-huge.h5\tthe frames attribute says 2^60\n";
  const std::string huge = WriteTakeFile("h5/dataset-declared-huge.h5");
  EditTakeFile(huge, [](hid_t take) {
    H5Ldelete(take, "points", H5P_DEFAULT);
    hsize_t dims[2] = { hsize_t(1) << 40, 3 };
    hsize_t chunk[2] = { 1024, 3 };
    const hid_t space = H5Screate_simple(2, dims, nullptr);
    const hid_t plist = H5Pcreate(H5P_DATASET_CREATE);
    H5Pset_chunk(plist, 2, chunk);
    const hid_t d = H5Dcreate2(
      take, "points", H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, plist, H5P_DEFAULT);
    H5Dclose(d);
    H5Pclose(plist);
    H5Sclose(space);
  });
  Index << "h5/dataset-declared-huge.h5\ta points dataset of 2^40 rows with no data stored\n";
  {
    const std::string valid = (fs::path(Out) / "h5/valid-small.h5").string();
    std::ifstream in(valid, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    Save("h5/truncated.h5", bytes.substr(0, bytes.size() / 2), "cut in half");
  }
  Save("h5/not-hdf5.h5", "not an HDF5 file\n", "text with a .h5 name");
  Save("h5/empty.h5", "", "an empty file");
}

// ---------------------------------------------------------------- names and kinds of file
void MakeOddFiles()
{
  const std::string valid = BVH("Frames: 2\nFrame Time: 0.01\n", BVHRows);
  Save("names/caf\xe9-latin1.bvh", valid,
    "issue 8 item 13: a valid take under a Latin-1 file name");
  Save("names/" + std::string(246, 'n') + ".bvh", valid,
    "issue 8 item 7: a 250-byte file name (convert it to a 250-byte .csv / .h5 name)");
  Save("names/with space, comma; quote\".bvh", valid, "a name with space, comma, quote");
  const std::string pipe = (fs::path(Out) / "names/pipe.c3d").string();
  fs::remove(pipe);
  if (::mkfifo(pipe.c_str(), 0644) == 0)
  {
    Index << "names/pipe.c3d\tissue 8 item 15: a named pipe with a .c3d name (blocked the "
             "reader)\n";
  }
  const std::string folder = (fs::path(Out) / "names/folder.bvh").string();
  fs::create_directories(folder);
  Index << "names/folder.bvh\ta folder with a .bvh name\n";
}
} // namespace

int main(int argc, char** argv)
{
  if (argc < 2 || argc > 3 || (argc == 3 && std::string(argv[2]) != "--big"))
  {
    std::cerr << "usage: mocap-make-hostile OUTDIR [--big]\n";
    return 2;
  }
  Out = argv[1];
  std::error_code ec;
  fs::create_directories(Out, ec);
  const std::size_t blank = argc == 3 ? (std::size_t(200) << 20) : (std::size_t(8) << 20);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  MakeBVH(blank);
  MakeC3D();
  MakeTRC(blank);
  MakeTables(blank);
  MakeHDF5();
  MakeOddFiles();
  Save("HOSTILE.txt", Index.str(), "this list");
  std::cout << Index.str();
  return Failures == 0 ? 0 : 1;
}
