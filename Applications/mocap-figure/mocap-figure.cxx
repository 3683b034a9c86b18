// mocap-figure IN... -o OUT: a complete figure of a take (index strip, differentiated strips,
// key poses, angle plot) as PNG, the plots as SVG or PDF, and optionally a video of the
// skeleton with the strip's cursor moving. Works without a display: a private Xvfb is started.
#include "MocapApplication.h"
#include "MocapDisplay.h"
#include "MocapFigure.h"
#include "MocapTakeIO.h"
#include "vtkMocapChartExport.h"
#include "vtkMocapIndexChart.h"
#include "vtkMocapSkeleton.h"
#include "vtkMocapSkeletonView.h"
#include "vtkMocapTake.h"
#include "vtkMocapTimeMarks.h"

#include "vtkAxis.h"
#include "vtkContextActor.h"
#include "vtkContextScene.h"
#include "vtkNew.h"
#include "vtkOggTheoraWriter.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPropCollection.h"
#include "vtkRendererCollection.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"
#include "vtkUnsignedCharArray.h"
#include "vtkWindowToImageFilter.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <glob.h>
#include <malloc.h>
#include <set>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <vector>

namespace
{
using mocap::app::InputError;
using mocap::app::UsageError;

std::string BaseName(const std::string& path)
{
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

std::string Stem(const std::string& path)
{
  const std::string base = BaseName(path);
  const std::size_t dot = base.rfind('.');
  return dot == std::string::npos || dot == 0 ? base : base.substr(0, dot);
}

bool IsDirectory(const std::string& path)
{
  struct stat st;
  return ::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

void ParseSize(const std::string& text, int& w, int& h)
{
  int a = 0, b = 0;
  char x = 0;
  std::istringstream in(text);
  if (!(in >> a >> x >> b) || (x != 'x' && x != 'X') || a < 64 || b < 64 || a > 16384 ||
    b > 16384)
  {
    throw UsageError("--size must be WIDTHxHEIGHT, 64 to 16384 pixels each: " + text);
  }
  w = a;
  h = b;
}

std::vector<std::string> SplitList(const std::string& text)
{
  std::vector<std::string> items;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ','))
  {
    if (!item.empty())
    {
      items.push_back(item);
    }
  }
  return items;
}

// Inputs may be quoted globs ("figures of 'takes/*.c3d'"): expand them here.
std::vector<std::string> Expand(const std::vector<std::string>& inputs)
{
  std::vector<std::string> files;
  for (const std::string& in : inputs)
  {
    if (in.find_first_of("*?[") == std::string::npos)
    {
      files.push_back(in);
      continue;
    }
    glob_t g{};
    if (::glob(in.c_str(), 0, nullptr, &g) == 0)
    {
      for (std::size_t i = 0; i < g.gl_pathc; ++i)
      {
        files.emplace_back(g.gl_pathv[i]);
      }
    }
    else
    {
      files.push_back(in); // reported as a missing file
    }
    ::globfree(&g);
  }
  return files;
}

std::string Title(const std::string& path, vtkPolyData* take, const std::string& format)
{
  const vtkIdType frames = vtkMocapTake::GetNumberOfFrames(take);
  const double rate = vtkMocapTake::GetFrameRate(take);
  char buffer[512];
  std::snprintf(buffer, sizeof(buffer),
    "%s   %lld frames at %g Hz (%.2f s), %d %s, %s%s%s", BaseName(path).c_str(),
    static_cast<long long>(frames), rate, rate > 0 ? frames / rate : 0.0,
    vtkMocapTake::GetNumberOfJoints(take),
    vtkMocapTake::HasOrientation(take) ? "joints" : "markers", format.c_str(),
    vtkMocapTake::GetUnits(take).empty() ? "" : ", lengths in ",
    vtkMocapTake::GetUnits(take).c_str());
  return buffer;
}

struct Job
{
  mocap::figure::Options Figure;
  mocap::app::ReadOptions Read;
};

mocap::app::LoadedTake Load(const std::string& input, const Job& job)
{
  mocap::app::LoadedTake loaded;
  std::string error;
  if (!mocap::app::ReadTake(input, job.Read, loaded, error))
  {
    throw InputError(error);
  }
  return loaded;
}

// One figure: PNG of everything, or SVG / PDF of the charts.
void MakeFigure(
  const std::string& input, const std::string& output, const Job& job, vtkRenderWindow* window)
{
  const mocap::app::LoadedTake loaded = Load(input, job);
  mocap::figure::Options options = job.Figure;
  const std::string ext = mocap::app::Extension(output);
  options.ChartsOnly = ext == "svg" || ext == "pdf";
  mocap::figure::Figure figure(window);
  const std::string problem =
    figure.Build(loaded.Take, Title(input, loaded.Take, loaded.Format), options);
  if (!problem.empty())
  {
    throw InputError(input + ": " + problem);
  }
  for (const std::string& note : figure.Notes())
  {
    std::fprintf(stderr, "mocap-figure: %s: %s\n", input.c_str(), note.c_str());
  }
  const std::string error = vtkMocapChartExport::Write(figure.Window(), output);
  if (!error.empty())
  {
    throw InputError(error);
  }
}

// ffmpeg as a child process that reads raw frames on its standard input. No shell: the file
// name is one argument, whatever characters it holds.
class FFmpegPipe
{
public:
  FFmpegPipe() = default;
  FFmpegPipe(const FFmpegPipe&) = delete;
  FFmpegPipe& operator=(const FFmpegPipe&) = delete;
  ~FFmpegPipe() { this->Finish(); }

  bool Start(const std::vector<std::string>& args)
  {
    int fds[2];
    if (::pipe(fds) != 0)
    {
      return false;
    }
    std::vector<char*> argv;
    for (const std::string& a : args)
    {
      argv.push_back(const_cast<char*>(a.c_str()));
    }
    argv.push_back(nullptr);
    this->Pid = ::fork();
    if (this->Pid == 0)
    {
      ::dup2(fds[0], STDIN_FILENO);
      ::close(fds[0]);
      ::close(fds[1]);
      ::execvp(argv[0], argv.data());
      ::_exit(127);
    }
    ::close(fds[0]);
    if (this->Pid < 0)
    {
      ::close(fds[1]);
      return false;
    }
    this->Fd = fds[1];
    // A failing ffmpeg must not end this process with SIGPIPE: the write says so.
    std::signal(SIGPIPE, SIG_IGN);
    return true;
  }

  bool Write(const unsigned char* data, std::size_t bytes)
  {
    while (bytes > 0 && this->Fd >= 0)
    {
      const ssize_t n = ::write(this->Fd, data, bytes);
      if (n < 0 && errno == EINTR)
      {
        continue;
      }
      if (n <= 0)
      {
        return false;
      }
      data += n;
      bytes -= static_cast<std::size_t>(n);
    }
    return this->Fd >= 0;
  }

  // Close its input and wait: true when ffmpeg exited with status 0.
  bool Finish()
  {
    if (this->Fd >= 0)
    {
      ::close(this->Fd);
      this->Fd = -1;
    }
    if (this->Pid <= 0)
    {
      return false;
    }
    int status = 0;
    while (::waitpid(this->Pid, &status, 0) < 0 && errno == EINTR)
    {
    }
    this->Pid = -1;
    return WIFEXITED(status) && WEXITSTATUS(status) == 0;
  }

private:
  pid_t Pid = -1;
  int Fd = -1;
};

// The video: the skeleton over time above the index strip with a moving cursor. Encoder
// "auto" (ffmpeg when on PATH, else Ogg Theora), "ffmpeg" or "theora".
void MakeVideo(const std::string& input, std::string output, const Job& job, double fps,
  int width, int height, const std::string& encoder)
{
  const mocap::app::LoadedTake loaded = Load(input, job);
  vtkPolyData* take = loaded.Take;
  const vtkIdType frames = vtkMocapTake::GetNumberOfFrames(take);
  const double rate = vtkMocapTake::GetFrameRate(take);
  const double start = vtkMocapTake::GetStartTime(take);
  if (frames < 1 || !(rate > 0))
  {
    throw InputError(input + ": the take has no frames or no frame rate");
  }
  const bool onPath = mocap::app::OnPath("ffmpeg");
  if (encoder == "ffmpeg" && !onPath)
  {
    throw InputError("--video-encoder ffmpeg: ffmpeg is not installed (apt-get install ffmpeg)");
  }
  const bool ffmpeg = encoder == "ffmpeg" || (encoder == "auto" && onPath);
  std::string ext = mocap::app::Extension(output);
  if (!ffmpeg && ext != "ogv" && ext != "ogg")
  {
    const std::size_t dot = output.rfind('.');
    output = (dot == std::string::npos ? output : output.substr(0, dot)) + ".ogv";
    ext = "ogv";
    std::fprintf(stderr, "mocap-figure: %s: writing Ogg Theora to %s\n",
      onPath ? "--video-encoder theora" : "ffmpeg is not installed (apt-get install ffmpeg)",
      output.c_str());
  }
  // Width and height even, as video encoders want.
  width &= ~1;
  height &= ~1;

  // The strip below (a figure with only the index part) and the skeleton above.
  mocap::figure::Options stripOptions = job.Figure;
  stripOptions.Width = width;
  stripOptions.Height = static_cast<int>(0.34 * height);
  stripOptions.Parts = { "index" };
  mocap::figure::Figure strip;
  const bool withStrip = strip.Build(loaded.Take, Title(input, take, loaded.Format),
                           stripOptions) == "" &&
    strip.Index() != nullptr;

  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(width, height);
  vtkNew<vtkRenderer> scene3d;
  scene3d->SetBackground(1, 1, 1);
  const double split = withStrip ? 0.34 : 0.0;
  scene3d->SetViewport(0, split, 1, 1);
  window->AddRenderer(scene3d);
  std::string note;
  const vtkSmartPointer<vtkPolyData> body =
    mocap::figure::SkeletonTake(take, job.Figure.BodyMapFile, note);
  vtkNew<vtkMocapSkeleton> skeleton;
  skeleton->SetInputData(body);
  vtkNew<vtkMocapSkeletonView> view;
  view->FitToTake(body);
  view->AddToRenderer(scene3d);
  vtkNew<vtkTextActor> clock;
  clock->GetTextProperty()->SetFontSize(18);
  clock->GetTextProperty()->SetColor(0.1, 0.1, 0.1);
  clock->SetDisplayPosition(12, height - 30);
  scene3d->AddActor2D(clock);
  vtkNew<vtkRenderer> stripRenderer;
  if (withStrip)
  {
    // Show the strip figure's chart scene in the lower part of this window.
    stripRenderer->SetViewport(0, 0, 1, split);
    stripRenderer->SetBackground(1, 1, 1);
    vtkRenderer* source = strip.Window()->GetRenderers()->GetFirstRenderer();
    vtkPropCollection* props = source->GetViewProps();
    props->InitTraversal();
    while (vtkProp* prop = props->GetNextProp())
    {
      if (auto* context = vtkContextActor::SafeDownCast(prop))
      {
        context->GetScene()->SetRenderer(stripRenderer);
        stripRenderer->AddActor(context);
      }
    }
    window->AddRenderer(stripRenderer);
  }

  const double duration = (frames - 1) / rate;
  const long long count = std::max<long long>(1, std::llround(duration * fps) + 1);
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  const std::string temporary = output + ".tmp-" + std::to_string(::getpid()) + "." +
    mocap::app::Extension(output);
  FFmpegPipe pipe;
  vtkNew<vtkOggTheoraWriter> ogg;
  if (ffmpeg)
  {
    std::ostringstream size, rate;
    size << width << "x" << height;
    rate << fps;
    const std::string container =
      ext == "ogv" || ext == "ogg" ? "ogg" : (ext == "webm" ? "webm" : "mp4");
    // H.264 in MP4 (libx264 is Debian's default), Theora in Ogg, VP9 in WebM; yuv420p so
    // that every player shows it. VTK's image rows run bottom to top: vflip.
    if (!pipe.Start({ "ffmpeg", "-nostdin", "-y", "-loglevel", "error", "-f", "rawvideo",
          "-pix_fmt", "rgb24", "-s", size.str(), "-r", rate.str(), "-i", "pipe:0", "-vf",
          "vflip", "-pix_fmt", "yuv420p", "-f", container, temporary }))
    {
      throw InputError("cannot start ffmpeg");
    }
  }
  else
  {
    ogg->SetInputConnection(grab->GetOutputPort());
    ogg->SetFileName(temporary.c_str());
    ogg->SetRate(static_cast<int>(std::lround(fps)));
    ogg->SetQuality(2);
  }
  vtkNew<mocap::app::TerminalProgress> progress;
  progress->SetLabel("video");
  bool started = false, failed = false;
  for (long long k = 0; k < count && !failed; ++k)
  {
    const double t = start + k / fps;
    skeleton->UpdateTimeStep(t);
    view->SetSkeleton(skeleton->GetOutput());
    view->Update();
    view->PlaceCamera(scene3d, job.Figure.Camera, body);
    char text[64];
    std::snprintf(text, sizeof(text), "t = %.2f s", t);
    clock->SetInput(text);
    strip.SetCursor(t);
    window->Render();
    grab->Modified();
    grab->Update();
    if (ffmpeg)
    {
      auto* pixels =
        vtkUnsignedCharArray::SafeDownCast(grab->GetOutput()->GetPointData()->GetScalars());
      const std::size_t bytes = static_cast<std::size_t>(width) * height * 3;
      failed = !pixels || static_cast<std::size_t>(pixels->GetNumberOfValues()) != bytes ||
        !pipe.Write(pixels->GetPointer(0), bytes);
    }
    else
    {
      if (!started)
      {
        ogg->Start();
        started = true;
      }
      ogg->Write();
      failed = ogg->GetError() != 0;
    }
    double fraction = static_cast<double>(k + 1) / count;
    progress->Execute(nullptr, vtkCommand::ProgressEvent, &fraction);
  }
  progress->Finish();
  if (ffmpeg)
  {
    failed = !pipe.Finish() || failed;
  }
  else if (started)
  {
    ogg->End();
  }
  struct stat st;
  if (failed || ::stat(temporary.c_str(), &st) != 0 || st.st_size == 0 ||
    std::rename(temporary.c_str(), output.c_str()) != 0)
  {
    std::remove(temporary.c_str());
    throw InputError("cannot write the video " + output);
  }
  std::fprintf(stderr, "mocap-figure: wrote %s (%lld frames at %g fps, %dx%d)\n",
    output.c_str(), count, fps, width, height);
}

// Many figures on all cores: one worker process per core (each its own X client), the
// parent draws the progress bar. Returns the number of failures.
int MakeFigures(const std::vector<std::pair<std::string, std::string>>& work, const Job& job,
  int jobs)
{
  vtkNew<mocap::app::TerminalProgress> progress;
  progress->SetLabel("figures");
  int failures = 0;
  if (jobs <= 1 || work.size() <= 1)
  {
    // One window for all the figures of this process (made here, after any fork).
    vtkNew<vtkRenderWindow> window;
    for (std::size_t i = 0; i < work.size(); ++i)
    {
      try
      {
        MakeFigure(work[i].first, work[i].second, job, window);
      }
      catch (const std::exception& e)
      {
        progress->Finish();
        std::fprintf(stderr, "mocap-figure: %s\n", e.what());
        ++failures;
      }
      double fraction = static_cast<double>(i + 1) / work.size();
      progress->Execute(nullptr, vtkCommand::ProgressEvent, &fraction);
    }
    progress->Finish();
    return failures;
  }
  int fds[2];
  if (::pipe(fds) != 0)
  {
    throw InputError("cannot start the workers");
  }
  std::vector<pid_t> workers;
  for (int w = 0; w < jobs; ++w)
  {
    std::fflush(stdout);
    std::fflush(stderr);
    const pid_t pid = ::fork();
    if (pid == 0)
    {
      ::close(fds[0]);
      vtkNew<vtkRenderWindow> window; // this worker's, reused for each of its figures
      for (std::size_t i = w; i < work.size(); i += jobs)
      {
        char status = '1';
        try
        {
          MakeFigure(work[i].first, work[i].second, job, window);
        }
        catch (const std::exception& e)
        {
          // A new line first only when a progress bar may be on that line.
          std::fprintf(stderr, "%smocap-figure: %s\n", ::isatty(STDERR_FILENO) ? "\n" : "",
            e.what());
          status = '0';
        }
        std::fflush(stderr);
        if (::write(fds[1], &status, 1) != 1)
        {
          break;
        }
      }
      ::close(fds[1]);
      // _exit: the parent owns the private X server and its exit handlers.
      ::_exit(0);
    }
    if (pid > 0)
    {
      workers.push_back(pid);
    }
  }
  ::close(fds[1]);
  std::size_t done = 0;
  char status;
  while (::read(fds[0], &status, 1) == 1)
  {
    ++done;
    failures += status == '1' ? 0 : 1;
    double fraction = static_cast<double>(done) / work.size();
    progress->Execute(nullptr, vtkCommand::ProgressEvent, &fraction);
  }
  ::close(fds[0]);
  for (pid_t pid : workers)
  {
    int code = 0;
    ::waitpid(pid, &code, 0);
  }
  progress->Finish();
  // A worker that died (not a bad file) leaves its files unreported.
  failures += static_cast<int>(work.size() - done);
  return failures;
}
} // namespace

int main(int argc, char** argv)
{
  // Figure after figure allocates and frees the same large buffers (images, text, glyphs):
  // kept in the heap instead of mapped and unmapped each time, they do not fault their pages
  // in again for every figure (about a sixth of the CPU time of a run of 20 figures).
  ::mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024);
  ::mallopt(M_TRIM_THRESHOLD, 256 * 1024 * 1024);
  CLI::App cli("Make a complete figure of a take: the motion index strip, its velocity and "
               "acceleration strips, key poses and the feature-angle plot, as PNG (or the "
               "plots as SVG or PDF); optionally a video of the skeleton. Needs no display: "
               "with DISPLAY unset a private Xvfb is started.",
    "mocap-figure");
  std::vector<std::string> inputs;
  std::string output, parts = "index,velocity,acceleration,poses,angles", size = "1600x900";
  std::string camera = "auto", plane = "x", poseTimes, format = "png", video;
  std::string videoSize = "1280x720", videoEncoder = "auto";
  double fps = 30.0;
  Job job;
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  cli.add_option("IN", inputs, "takes (.bvh, .c3d, .trc, .h5, ...) or quoted globs")
    ->required();
  cli.add_option("-o,--output", output,
       "the figure (.png, or .svg / .pdf for the plots only); with several inputs a folder")
    ->required();
  cli.add_option("--parts", parts,
    "comma-separated parts, top to bottom: index, velocity, acceleration, poses, angles");
  cli.add_option("--size", size, "figure size in pixels, WIDTHxHEIGHT (default 1600x900)");
  cli.add_option("--dpi", job.Figure.Dpi, "text scale as dots per inch (default 96)")
    ->check(CLI::Range(24.0, 600.0));
  cli.add_option("--poses", job.Figure.Poses, "number of key poses (default 6)")
    ->check(CLI::Range(1, 24));
  cli.add_option("--pose-times", poseTimes, "comma-separated pose times in seconds");
  cli.add_option("--camera", camera, "key-pose camera: auto (across the motion), front, side, top")
    ->check(CLI::IsMember({ "auto", "front", "side", "top" }));
  cli.add_option("--rows", job.Figure.Rows, "comma-separated index rows, e.g. RightKnee,LeftKnee");
  cli.add_option("--plane-normal", plane, "index plane normal: x (default), y or z")
    ->check(CLI::IsMember({ "x", "y", "z" }));
  cli.add_option("--body-map", job.Figure.BodyMapFile, "a JSON body map for the index");
  cli.add_option("--format", format, "with several inputs: png (default), svg or pdf")
    ->check(CLI::IsMember({ "png", "svg", "pdf" }));
  cli.add_option("-j,--jobs", jobs, "figures made at once (default: all cores)")
    ->check(CLI::Range(1, 256));
  cli.add_option("--video", video,
    "also a video of the skeleton and the strip (.mp4 through ffmpeg; .ogv without it)");
  cli.add_option("--fps", fps, "video frames per second (default 30)")
    ->check(CLI::Range(1.0, 240.0));
  cli.add_option("--video-size", videoSize, "video size, WIDTHxHEIGHT (default 1280x720)");
  cli.add_option("--video-encoder", videoEncoder,
    "auto (default: ffmpeg when installed, else Ogg Theora through VTK), ffmpeg or theora")
    ->check(CLI::IsMember({ "auto", "ffmpeg", "theora" }));
  cli.add_option("--units", job.Read.LengthUnit, "convert lengths to this unit (mm, cm, m)");
  cli.add_option("--file-units", job.Read.FileUnits,
    "the length unit of a BVH file, which does not record it (mm, cm, m, in, ft)");
  return mocap::app::Run(cli, argc, argv, [&] {
    ParseSize(size, job.Figure.Width, job.Figure.Height);
    int videoWidth = 1280, videoHeight = 720;
    ParseSize(videoSize, videoWidth, videoHeight);
    job.Figure.Parts = SplitList(parts);
    for (const std::string& p : job.Figure.Parts)
    {
      const auto& known = mocap::figure::PartNames();
      if (std::find(known.begin(), known.end(), p) == known.end())
      {
        throw UsageError("unknown part '" + p +
          "' (parts: index, velocity, acceleration, poses, angles)");
      }
    }
    if (job.Figure.Parts.empty())
    {
      throw UsageError("--parts names no part");
    }
    for (const std::string& t : SplitList(poseTimes))
    {
      try
      {
        job.Figure.PoseTimes.push_back(std::stod(t));
      }
      catch (const std::exception&)
      {
        throw UsageError("--pose-times: not a number: " + t);
      }
    }
    job.Figure.Camera = camera == "auto" ? 0 : (camera == "front" ? 1 : (camera == "side" ? 2 : 3));
    job.Figure.PlaneNormal = plane == "x" ? 0 : (plane == "y" ? 1 : 2);
    const std::vector<std::string> files = Expand(inputs);
    std::vector<std::pair<std::string, std::string>> work;
    const bool folder = files.size() > 1 || IsDirectory(output) ||
      (!output.empty() && output.back() == '/');
    if (folder)
    {
      if (!IsDirectory(output) && ::mkdir(output.c_str(), 0777) != 0)
      {
        throw InputError("cannot make the folder " + output);
      }
      std::set<std::string> taken;
      for (const std::string& file : files)
      {
        std::string name = Stem(file);
        for (int k = 2; !taken.insert(name).second; ++k)
        {
          name = Stem(file) + "-" + std::to_string(k);
        }
        work.emplace_back(file, output + (output.back() == '/' ? "" : "/") + name + "." + format);
      }
    }
    else
    {
      if (!vtkMocapChartExport::IsWritable(output))
      {
        throw UsageError("OUT must be a .png, .svg or .pdf file (or a folder): " + output);
      }
      work.emplace_back(files.front(), output);
    }
    for (const auto& w : work)
    {
      if (w.first == w.second)
      {
        throw UsageError("OUT is the input file; refusing to overwrite it: " + w.first);
      }
    }
    if (!video.empty() && files.size() != 1)
    {
      throw UsageError("--video takes one input");
    }
    if (!video.empty() && videoEncoder == "ffmpeg" && !mocap::app::OnPath("ffmpeg"))
    {
      throw InputError("--video-encoder ffmpeg: ffmpeg is not installed (apt-get install ffmpeg)");
    }
    // Before any render window exists: VTK aborts the process without a display.
    const std::string display = mocap::app::EnsureDisplay(
      true, std::max(job.Figure.Width, videoWidth), std::max(job.Figure.Height, videoHeight));
    if (!display.empty())
    {
      throw InputError(display);
    }
    const int failures = MakeFigures(work, job, jobs);
    if (!video.empty())
    {
      MakeVideo(files.front(), video, job, fps, videoWidth, videoHeight, videoEncoder);
    }
    if (failures > 0)
    {
      throw InputError(std::to_string(failures) + " of " + std::to_string(work.size()) +
        " figures could not be made");
    }
  });
}
