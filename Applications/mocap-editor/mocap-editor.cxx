// mocap-editor FILE: the motion editor of Kihira & Saitoh. A 3-D body view, the index strip as
// timeline (cursor follows playback; drag on it to select), a time slider, and keys for cut,
// copy, paste at the cursor, undo and redo through vtkMocapEditList, play/pause and save.
// Recorded interaction (vtkInteractorEventRecorder) can be replayed with --play for tests.
#include "MocapApplication.h"
#include "MocapDisplay.h"
#include "MocapSkeletonKernels.h"
#include "MocapTakeIO.h"
#include "vtkMocapBodyMap.h"
#include "vtkMocapChartExport.h"
#include "vtkMocapEditList.h"
#include "vtkMocapHDF5Reader.h"
#include "vtkMocapIndexChart.h"
#include "vtkMocapMotionIndex.h"
#include "vtkMocapSkeleton.h"
#include "vtkMocapSkeletonView.h"
#include "vtkMocapTake.h"
#include "vtkMocapTimeMarks.h"

#include "vtkAxis.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkContextActor.h"
#include "vtkContextScene.h"
#include "vtkErrorCode.h"
#include "vtkImageData.h"
#include "vtkInteractorEventRecorder.h"
#include "vtkInteractorStyleTrackballCamera.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper2D.h"
#include "vtkProperty2D.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkSliderRepresentation2D.h"
#include "vtkSliderWidget.h"
#include "vtkTable.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"
#include "vtkTexture.h"
#include "vtkTexturedActor2D.h"
#include "vtkFloatArray.h"
#include "vtkPointData.h"
#include "vtkTimerLog.h"
#include "vtkWindowToImageFilter.h"
#include "vtkCellArray.h"
#include "vtkActor2D.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <sys/resource.h>
#include <thread>

// Two Xlib functions, declared as <X11/Xlib.h> does (its macros, Status among them, would
// clash with the names here).
extern "C"
{
  struct _XDisplay;
  _XDisplay* XOpenDisplay(const char* name);
  int XCloseDisplay(_XDisplay* display);
}

namespace
{
const char* HelpText =
  "keys\n"
  "  space      play / pause\n"
  "  Left Right previous / next frame (Shift: 1 s)\n"
  "  Home End   first / last frame\n"
  "  drag strip select a range; click strip: move the cursor\n"
  "  x          cut the selection\n"
  "  c          copy the selection\n"
  "  v          paste the clipboard at the cursor\n"
  "  f          fill the selection: re-interpolate it from the frames around it\n"
  "  z / y      undo / redo\n"
  "  s          save (never over the input unless --overwrite)\n"
  "  p          screenshot (PNG beside the output)\n"
  "  h          show / hide these keys\n"
  "  q, Escape  quit\n"
  "mouse elsewhere: rotate (left), pan (middle), zoom (wheel)";

// Reads the take on a thread of its own while the window runs (the take can take seconds): for
// a long .h5 take first a preview (every k-th frame, vtkMocapHDF5Reader's FrameStride) so the
// poses and the strip show at once, then the whole take. The thread uses only VTK objects it
// made; main takes the results once Stage says they are there (polled by a repeating timer)
// and never touches them before. Only this thread reads HDF5 while it runs.
struct Loader
{
  std::string Path;
  mocap::app::ReadOptions Options;
  vtkIdType PreviewFrames = 20000; // a preview when the take has more than twice these
  std::atomic<int> Stage{ 0 };     // 0 reading, 1 preview there, 2 take there (or failed)
  std::atomic<double> Progress{ 0.0 };
  // After the preview the thread waits until main has drawn it (the whole read would slow
  // that down) and, with --play-loading, replayed the events.
  std::atomic<bool> Hold{ true };
  // Set when main ends before releasing Hold (e.g. no display): the thread stops after the
  // preview instead of reading the whole take.
  std::atomic<bool> Cancel{ false };
  vtkSmartPointer<vtkPolyData> Preview;
  int PreviewStride = 1;
  vtkIdType TakeFrames = 0;
  mocap::app::LoadedTake Read;
  bool ReadOk = false;
  std::string Error;
  std::thread Worker;

  Loader() = default;
  ~Loader()
  {
    this->Cancel = true;
    this->Hold = false;
    this->Join();
  }
  Loader(const Loader&) = delete;
  Loader& operator=(const Loader&) = delete;
  void Start() { this->Worker = std::thread([this] { this->Run(); }); }
  void Join()
  {
    if (this->Worker.joinable())
    {
      this->Worker.join();
    }
  }

private:
  // The reader's progress, from this thread: only the number (main draws it).
  class Progressed : public vtkCommand
  {
  public:
    static Progressed* New() { return new Progressed; }
    std::atomic<double>* Value = nullptr;
    void Execute(vtkObject*, unsigned long event, void* data) override
    {
      if (event == vtkCommand::ProgressEvent && data)
      {
        this->Value->store(*static_cast<double*>(data));
      }
    }
  };

  void ReadPreview()
  {
    if (this->PreviewFrames <= 0 || mocap::app::Extension(this->Path) != "h5")
    {
      return;
    }
    vtkNew<vtkMocapHDF5Reader> reader;
    reader->SetFileName(this->Path.c_str());
    reader->SetTakeName(this->Options.TakeName.c_str());
    mocap::app::ClearVTKError();
    reader->UpdateInformation();
    vtkIdType frames = 0;
    int joints = 0;
    double rate = 0.0, start = 0.0;
    if (!vtkMocapTake::GetTakeInformation(
          reader->GetOutputInformation(0), frames, joints, rate, start) ||
      frames <= 2 * this->PreviewFrames)
    {
      return; // a short take (or one the whole read will explain): no preview
    }
    this->TakeFrames = frames;
    const vtkIdType stride = (frames + this->PreviewFrames - 1) / this->PreviewFrames;
    reader->SetFrameStride(static_cast<int>(stride));
    reader->Update();
    if (reader->GetErrorCode() == vtkErrorCode::NoError && mocap::app::LastVTKError().empty())
    {
      vtkNew<vtkPolyData> preview;
      preview->ShallowCopy(reader->GetOutput());
      this->Preview = preview;
      this->PreviewStride = static_cast<int>(stride);
    }
  }

  void Run()
  {
    try
    {
      this->ReadPreview();
    }
    catch (const std::bad_alloc&)
    {
      this->Preview = nullptr;
    }
    this->Stage.store(1);
    while (this->Hold.load())
    {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    if (this->Cancel.load())
    {
      this->Stage.store(2);
      return;
    }
    vtkNew<Progressed> progress;
    progress->Value = &this->Progress;
    try
    {
      this->ReadOk = mocap::app::ReadTake(this->Path, this->Options, this->Read, this->Error,
        progress);
    }
    catch (const std::bad_alloc&)
    {
      this->ReadOk = false;
      this->Error = this->Path + ": not enough memory to read it";
    }
    this->Stage.store(2);
  }
};

// Process CPU time (user + system, every thread of this process) in seconds.
double CPUSeconds()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_utime.tv_sec + usage.ru_stime.tv_sec +
    1e-6 * (usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

// The editor's state and its pieces, shared by the interactor style and main.
struct Editor
{
  std::string Input, Output, Format;
  bool Overwrite = false;
  int Width = 1280, Height = 800;
  vtkNew<vtkMocapEditList> Edits;
  vtkSmartPointer<vtkPolyData> Take;
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkRenderer> Scene3D, Overlay;
  vtkNew<vtkContextActor> ChartActor;
  vtkNew<vtkMocapIndexChart> Strip;
  vtkNew<vtkMocapMotionIndex> Index;
  vtkNew<vtkMocapBodyMap> Map;
  vtkNew<vtkMocapSkeleton> Skeleton;
  vtkNew<vtkMocapSkeletonView> View;
  vtkNew<vtkTextActor> Status, Help, Message;
  vtkNew<vtkSliderRepresentation2D> SliderRep;
  vtkNew<vtkSliderWidget> Slider;
  // The strip chart is drawn once per take into StripImage (a vtkContextActor repaints every
  // item, text included, on every render); only the cursor and the selection move on scrub.
  // The image is a texture on a quad, uploaded once per take (vtkImageMapper would convert
  // and upload the whole image on every render: a fifth of a scrub step under llvmpipe).
  vtkNew<vtkImageData> StripImage;
  vtkNew<vtkTexture> StripTexture;
  vtkNew<vtkPolyData> StripQuad;
  vtkNew<vtkPolyDataMapper2D> StripMapper;
  vtkNew<vtkTexturedActor2D> StripActor;
  vtkNew<vtkPolyData> CursorLine, SelectionBox;
  vtkNew<vtkActor2D> CursorActor, SelectionActor;
  bool StripStale = true;
  bool HasIndex = false;
  // The window comes up first and the take is read after it, with its progress on the window;
  // until the take has arrived (Loaded) the keys only say that it is being read.
  bool Loaded = false;
  // Before that, a long .h5 take's preview (every PreviewStride-th frame) can be shown and
  // navigated (not edited).
  bool Previewing = false;
  int PreviewStride = 1;
  Loader Load;
  double Time = 0.0;
  double Selection[2] = { 0.0, 0.0 };
  bool Playing = false;
  double PlayClock = 0.0;
  int Saves = 0;
  bool Failed = false; // the take could not be read (e.Load.Error says why)
  double ArriveSeconds = 0.0; // the take's hand-over: edit list, index, strip, views
  bool EventsWhileReading = false; // --play-loading's events still to be replayed

  // The strip's plot area in pixels (see the layout in Build).
  double StripX0() const { return 110.0; }
  double StripX1() const { return this->Width - 170.0; }
  double StripY0() const { return 0.13 * this->Height; }
  double StripY1() const { return 0.35 * this->Height; }

  vtkIdType Frames() const { return this->Take ? vtkMocapTake::GetNumberOfFrames(this->Take) : 0; }
  double Rate() const
  {
    return this->Take ? std::max(1e-9, vtkMocapTake::GetFrameRate(this->Take)) : 1.0;
  }
  double Start() const { return this->Take ? vtkMocapTake::GetStartTime(this->Take) : 0.0; }
  double End() const { return this->Start() + (this->Frames() - 1) / this->Rate(); }
  vtkIdType FrameAt(double t) const
  {
    return mocap::skeleton::FrameAtTime(t, this->Start(), this->Rate(), this->Frames());
  }

  double TimeAtX(double x) const
  {
    const double span0 = this->Start(), span1 = this->Start() + this->Frames() / this->Rate();
    const double u = (x - this->StripX0()) / (this->StripX1() - this->StripX0());
    return std::min(this->End(), std::max(this->Start(), span0 + u * (span1 - span0)));
  }
  bool InStrip(int x, int y) const
  {
    return x >= this->StripX0() - 4 && x <= this->StripX1() + 4 && y >= this->StripY0() &&
      y <= this->StripY1();
  }

  void Say(const std::string& text)
  {
    this->Message->SetInput(text.c_str());
    std::fprintf(stderr, "mocap-editor: %s\n", text.c_str());
  }

  // After an edit (or at the start): the take changed.
  void TakeChanged() { this->ShowTake(this->Edits->GetOutput()); }

  // Show `take` (the edit list's output, or the preview while the take is read).
  void ShowTake(vtkPolyData* take)
  {
    this->Take = take;
    this->Skeleton->SetInputData(this->Take);
    this->View->FitToTake(this->Take);
    this->HasIndex = false;
    if (vtkMocapTake::GetNumberOfFrames(this->Take) > 0)
    {
      this->Index->SetInputData(this->Take);
      this->Index->SetBodyMap(this->Map);
      // The reading thread may report through the same error text meanwhile: not used then.
      const bool reading = this->Previewing;
      if (!reading)
      {
        mocap::app::ClearVTKError();
      }
      this->Index->Update();
      this->HasIndex = this->Index->GetOutput()->GetNumberOfPoints() > 0;
      if (!this->HasIndex && !reading)
      {
        this->Say("no motion index: " + mocap::app::LastVTKError());
      }
    }
    this->Strip->SetVisible(this->HasIndex);
    if (this->HasIndex)
    {
      this->Strip->SetIndex(this->Index->GetOutput());
      this->Strip->GetMarks()->SetEventsFromTake(this->Take->GetFieldData());
    }
    this->StripStale = true;
    this->SliderRep->SetMinimumValue(this->Start());
    this->SliderRep->SetMaximumValue(std::max(this->End(), this->Start() + 1e-6));
    this->SetTime(this->Time);
  }

  void SetTime(double t)
  {
    this->Time = std::min(this->End(), std::max(this->Start(), t));
    this->Skeleton->UpdateTimeStep(this->Time);
    this->View->SetSkeleton(this->Skeleton->GetOutput());
    this->View->Update();
    this->Follow();
    this->PlaceMarks();
    this->SliderRep->SetValue(this->Time);
    this->UpdateStatus();
  }

  double XAtTime(double t) const
  {
    const double span0 = this->Start(), span1 = this->Start() + this->Frames() / this->Rate();
    return this->StripX0() + (t - span0) / (span1 - span0) * (this->StripX1() - this->StripX0());
  }

  // The cursor line and the selection box over the strip image, in window pixels.
  void PlaceMarks()
  {
    const double x = this->XAtTime(this->Time), y0 = this->StripY0(), y1 = this->StripY1();
    vtkPoints* line = this->CursorLine->GetPoints();
    line->SetPoint(0, x, y0, 0.0);
    line->SetPoint(1, x, y1, 0.0);
    line->Modified();
    const bool selected = this->Selection[1] > this->Selection[0];
    const double s0 = this->XAtTime(this->Selection[0]), s1 = this->XAtTime(this->Selection[1]);
    vtkPoints* box = this->SelectionBox->GetPoints();
    box->SetPoint(0, s0, y0, 0.0);
    box->SetPoint(1, s1, y0, 0.0);
    box->SetPoint(2, s1, y1, 0.0);
    box->SetPoint(3, s0, y1, 0.0);
    box->Modified();
    this->CursorActor->SetVisibility(this->HasIndex);
    this->SelectionActor->SetVisibility(this->HasIndex && selected);
  }

  // Draw the strip chart alone into StripImage (once per take; see StripImage).
  void RedrawStrip()
  {
    this->StripStale = false;
    this->StripActor->SetVisibility(false);
    if (!this->HasIndex)
    {
      return;
    }
    const int cursor = this->CursorActor->GetVisibility();
    const int selection = this->SelectionActor->GetVisibility();
    const int status = this->Status->GetVisibility(), message = this->Message->GetVisibility();
    this->CursorActor->SetVisibility(false);
    this->SelectionActor->SetVisibility(false);
    this->Status->SetVisibility(false);
    this->Message->SetVisibility(false);
    this->SliderRep->SetVisibility(false);
    this->Scene3D->DrawOff();
    this->ChartActor->SetVisibility(true);
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(this->Window);
    grab->SetViewport(0.0, 0.0, 1.0, 0.4);
    grab->ReadFrontBufferOff();
    grab->ShouldRerenderOn();
    grab->SetInputBufferTypeToRGB();
    grab->Update();
    this->StripImage->DeepCopy(grab->GetOutput());
    this->StripImage->SetOrigin(0.0, 0.0, 0.0);
    int extent[6];
    this->StripImage->GetExtent(extent);
    this->StripImage->SetExtent(0, extent[1] - extent[0], 0, extent[3] - extent[2], 0, 0);
    // The quad covers the image's pixels one to one (nearest texels: the picture unchanged).
    const double w = extent[1] - extent[0] + 1, h = extent[3] - extent[2] + 1;
    vtkPoints* corners = this->StripQuad->GetPoints();
    corners->SetPoint(0, 0.0, 0.0, 0.0);
    corners->SetPoint(1, w, 0.0, 0.0);
    corners->SetPoint(2, w, h, 0.0);
    corners->SetPoint(3, 0.0, h, 0.0);
    corners->Modified();
    this->StripTexture->Modified();
    this->ChartActor->SetVisibility(false);
    this->Scene3D->DrawOn();
    this->SliderRep->SetVisibility(true);
    this->CursorActor->SetVisibility(cursor);
    this->SelectionActor->SetVisibility(selection);
    this->Status->SetVisibility(status);
    this->Message->SetVisibility(message);
    this->StripActor->SetVisibility(true);
  }

  // Before each render: the strip image is redrawn only after the take changed.
  void Prepare()
  {
    if (this->StripStale)
    {
      this->RedrawStrip();
    }
  }

  // Keep the body in view: move the camera with the body's centre, keep its direction.
  void Follow()
  {
    vtkPolyData* s = this->Skeleton->GetOutput();
    if (!s || s->GetNumberOfPoints() == 0)
    {
      return;
    }
    double c[3] = { 0, 0, 0 };
    int n = 0;
    for (vtkIdType j = 0; j < s->GetNumberOfPoints(); ++j)
    {
      double p[3];
      s->GetPoint(j, p);
      if (std::isfinite(p[0] + p[1] + p[2]))
      {
        c[0] += p[0];
        c[1] += p[1];
        c[2] += p[2];
        ++n;
      }
    }
    if (n == 0)
    {
      return;
    }
    double up[3];
    this->View->GetUp(up);
    const double floor = this->View->GetFloor(), height = this->View->GetBodyHeight();
    for (double& v : c)
    {
      v /= n;
    }
    // Height fixed at the middle of the body so the floor does not bob.
    const double along = c[0] * up[0] + c[1] * up[1] + c[2] * up[2];
    for (int k = 0; k < 3; ++k)
    {
      c[k] += (floor + 0.5 * height - along) * up[k];
    }
    vtkCamera* camera = this->Scene3D->GetActiveCamera();
    double f[3], p[3];
    camera->GetFocalPoint(f);
    camera->GetPosition(p);
    camera->SetFocalPoint(c);
    camera->SetPosition(p[0] + c[0] - f[0], p[1] + c[1] - f[1], p[2] + c[2] - f[2]);
  }

  void UpdateStatus()
  {
    char text[512];
    const int steps = this->Edits->GetNumberOfSteps();
    std::string last = steps > 0 ? this->Edits->GetStepText(steps - 1) : std::string("none");
    // The preview's frames are numbered as the take's (1 in PreviewStride of them).
    const vtkIdType frame =
      this->FrameAt(this->Time) * (this->Previewing ? this->PreviewStride : 1);
    const vtkIdType frames = this->Previewing ? this->Load.TakeFrames : this->Frames();
    std::snprintf(text, sizeof(text),
      "t = %.3f s  frame %lld / %lld%s   selection %s   edits %d (undo z%s)   last: %s%s",
      this->Time, static_cast<long long>(frame), static_cast<long long>(frames),
      this->Previewing ? " (preview)" : "",
      this->Selection[1] > this->Selection[0]
        ? (std::to_string(this->Selection[0]).substr(0, 6) + "-" +
            std::to_string(this->Selection[1]).substr(0, 6) + " s")
            .c_str()
        : "none",
      steps, this->Edits->CanRedo() ? ", redo y" : "", last.c_str(),
      this->Playing ? "   [playing]" : "");
    this->Status->SetInput(text);
  }

  std::string SelectionRange() const
  {
    const vtkIdType f0 = this->FrameAt(this->Selection[0]);
    const vtkIdType f1 = this->FrameAt(this->Selection[1]) + 1;
    return std::to_string(f0) + ":" + std::to_string(f1);
  }

  void Edit(char key)
  {
    bool ok = false;
    std::string what;
    const bool selected = this->Selection[1] > this->Selection[0];
    switch (key)
    {
      case 'x':
      case 'c':
        if (!selected)
        {
          this->Say("select a range on the strip first (drag on it)");
          return;
        }
        what = (key == 'x' ? "cut " : "copy ") + this->SelectionRange();
        ok = key == 'x' ? this->Edits->Cut(this->SelectionRange().c_str())
                        : this->Edits->Copy(this->SelectionRange().c_str());
        if (ok && key == 'x')
        {
          this->Time = this->Selection[0];
          this->Selection[0] = this->Selection[1] = 0.0;
        }
        break;
      case 'v':
        what = "paste " + std::to_string(this->FrameAt(this->Time));
        ok = this->Edits->Paste(std::to_string(this->FrameAt(this->Time)).c_str());
        break;
      case 'z':
        what = "undo";
        ok = this->Edits->Undo();
        break;
      case 'y':
        what = "redo";
        ok = this->Edits->Redo();
        break;
      case 'f':
        if (!selected)
        {
          this->Say("select a range on the strip first (drag on it)");
          return;
        }
        what = "fill " + this->SelectionRange();
        ok = this->Edits->Fill(this->SelectionRange().c_str());
        break;
      default:
        return;
    }
    if (!ok)
    {
      const std::string why = this->Edits->GetLastError();
      this->Say(what + ": " + (why.empty() ? std::string("nothing to do") : why));
      return;
    }
    this->Say(what);
    this->TakeChanged();
  }

  std::string SavePath() const
  {
    if (!this->Output.empty())
    {
      return this->Output;
    }
    const std::size_t dot = this->Input.rfind('.');
    const std::string stem = dot == std::string::npos ? this->Input : this->Input.substr(0, dot);
    const std::string ext = dot == std::string::npos ? "h5" : this->Input.substr(dot + 1);
    return stem + "-edited." + ext;
  }

  bool Save()
  {
    const std::string path = this->SavePath();
    if (path == this->Input && !this->Overwrite)
    {
      this->Say("not saving over the input " + path + " (start with --overwrite to allow it)");
      return false;
    }
    mocap::app::LoadedTake out;
    out.Take = this->Take;
    out.Analog = this->Edits->GetAnalogOutput();
    out.Format = this->Format;
    std::string error;
    if (!mocap::app::WriteTake(out, path, error))
    {
      this->Say("cannot save: " + error);
      return false;
    }
    ++this->Saves;
    this->Say("saved " + path + " (" + std::to_string(this->Frames()) + " frames)");
    return true;
  }
};

bool Poll(Editor& e, bool& done);

class EditorStyle : public vtkInteractorStyleTrackballCamera
{
public:
  static EditorStyle* New();
  vtkTypeMacro(EditorStyle, vtkInteractorStyleTrackballCamera);
  Editor* E = nullptr;

  void OnLeftButtonDown() override
  {
    int* p = this->Interactor->GetEventPosition();
    if (!this->E->Loaded && !this->E->Previewing && this->E->InStrip(p[0], p[1]))
    {
      return; // nothing to select yet
    }
    if (this->E->HasIndex && this->E->InStrip(p[0], p[1]))
    {
      this->Dragging = true;
      this->Anchor = this->E->TimeAtX(p[0]);
      this->E->Selection[0] = this->E->Selection[1] = 0.0;
      this->E->SetTime(this->Anchor);
      this->Render();
      return;
    }
    this->Superclass::OnLeftButtonDown();
  }
  void OnMouseMove() override
  {
    if (this->Dragging)
    {
      const double t = this->E->TimeAtX(this->Interactor->GetEventPosition()[0]);
      this->E->Selection[0] = std::min(this->Anchor, t);
      this->E->Selection[1] = std::max(this->Anchor, t);
      this->E->SetTime(t);
      this->Render();
      return;
    }
    this->Superclass::OnMouseMove();
  }
  void OnLeftButtonUp() override
  {
    if (this->Dragging)
    {
      this->Dragging = false;
      this->Render();
      return;
    }
    this->Superclass::OnLeftButtonUp();
  }
  void OnChar() override
  {
    // Every key is the editor's (the trackball style's w/s/e/... would change the view).
    const char key = this->Interactor->GetKeyCode();
    const std::string sym = this->Interactor->GetKeySym() ? this->Interactor->GetKeySym() : "";
    Editor& e = *this->E;
    const bool edit = key == 'x' || key == 'c' || key == 'v' || key == 'z' || key == 'y' ||
      key == 'f' || key == 's';
    if (!e.Loaded && (key == 'q' || sym == "Escape"))
    {
      // Quit while the take is read: close the window now, do not wait for the read.
      e.Window->Finalize();
      std::fflush(stdout);
      std::_Exit(0);
    }
    if (!e.Loaded && !e.Previewing && key != 'h')
    {
      e.Say("still reading " + e.Input + ": the keys work once the take is here");
    }
    else if (!e.Loaded && edit)
    {
      e.Say("still reading " + e.Input + " (1 frame in " + std::to_string(e.PreviewStride) +
        " shown): edits once the whole take is here");
    }
    else if (key == ' ' || sym == "space")
    {
      e.Playing = !e.Playing;
      e.PlayClock = vtkTimerLog::GetUniversalTime();
      if (e.Playing && e.Time >= e.End())
      {
        e.SetTime(e.Start());
      }
      e.UpdateStatus();
    }
    else if (sym == "Left" || sym == "Right")
    {
      const double step = this->Interactor->GetShiftKey() ? 1.0 : 1.0 / e.Rate();
      e.SetTime(e.Time + (sym == "Left" ? -step : step));
    }
    else if (sym == "Home" || sym == "End")
    {
      e.SetTime(sym == "Home" ? e.Start() : e.End());
    }
    else if (key == 'x' || key == 'c' || key == 'v' || key == 'z' || key == 'y' || key == 'f')
    {
      e.Edit(key);
    }
    else if (key == 's')
    {
      e.Save();
    }
    else if (key == 'p')
    {
      const std::string shot = e.SavePath() + ".png";
      const std::string error = vtkMocapChartExport::Write(e.Window, shot);
      e.Say(error.empty() ? "screenshot " + shot : error);
    }
    else if (key == 'h')
    {
      e.Help->SetVisibility(!e.Help->GetVisibility());
    }
    else if (key == 'q' || sym == "Escape")
    {
      this->Interactor->TerminateApp();
      return;
    }
    this->Render();
  }
  void OnKeyPress() override {}
  void OnTimer() override
  {
    Editor& e = *this->E;
    bool done = false;
    if (Poll(e, done))
    {
      this->Render();
    }
    if (e.Failed)
    {
      this->Interactor->TerminateApp();
      return;
    }
    if (!e.Playing)
    {
      return;
    }
    const double now = vtkTimerLog::GetUniversalTime();
    double t = e.Time + (now - e.PlayClock);
    e.PlayClock = now;
    if (t >= e.End())
    {
      t = e.End();
      e.Playing = false;
    }
    e.SetTime(t);
    this->Render();
  }
  void Render()
  {
    this->E->Prepare();
    this->Interactor->Render();
  }

private:
  bool Dragging = false;
  double Anchor = 0.0;
};
vtkStandardNewMacro(EditorStyle);

double SecondsSince(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void Build(Editor& e)
{
  const int W = e.Width, H = e.Height;
  e.Window->SetSize(W, H);
  e.Window->SetWindowName(("mocap-editor " + e.Input).c_str());
  e.Window->SetMultiSamples(0);
  e.Overlay->SetBackground(1, 1, 1);
  e.Overlay->SetViewport(0, 0, 1, 0.4);
  e.Overlay->AddActor(e.ChartActor);
  e.ChartActor->GetScene()->SetRenderer(e.Overlay);
  e.Scene3D->SetBackground(1, 1, 1);
  e.Scene3D->SetViewport(0, 0.4, 1, 1);
  e.Window->AddRenderer(e.Overlay);
  e.Window->AddRenderer(e.Scene3D);
  e.View->AddToRenderer(e.Scene3D);
  // Scrubbing redraws the body on every step: spheres and tubes of fewer facets (a joint is
  // about a dozen pixels wide here) draw a scrub step 2 ms faster with llvmpipe.
  e.View->SetSphereResolution(12);
  e.View->SetTubeSides(8);

  e.Strip->SetTargetWidth(static_cast<int>(e.StripX1() - e.StripX0()));
  e.Strip->SetTitle("motion index (drag to select)");
  // The overlay renderer is the lower 40 % of the window: scene pixels are window pixels.
  e.Strip->LayOut(static_cast<float>(e.StripX0()), static_cast<float>(e.StripY0()),
    static_cast<float>(e.StripX1() - e.StripX0()), static_cast<float>(e.StripY1() - e.StripY0()));
  e.ChartActor->GetScene()->AddItem(e.Strip);
  e.ChartActor->SetVisibility(false);
  {
    vtkNew<vtkPoints> corners;
    corners->SetNumberOfPoints(4);
    vtkNew<vtkFloatArray> uv;
    uv->SetName("TCoords");
    uv->SetNumberOfComponents(2);
    const float texel[4][2] = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } };
    for (vtkIdType i = 0; i < 4; ++i)
    {
      corners->SetPoint(i, 0.0, 0.0, 0.0);
      uv->InsertNextTypedTuple(texel[i]);
    }
    vtkNew<vtkCellArray> quad;
    const vtkIdType ids[4] = { 0, 1, 2, 3 };
    quad->InsertNextCell(4, ids);
    e.StripQuad->SetPoints(corners);
    e.StripQuad->SetPolys(quad);
    e.StripQuad->GetPointData()->SetTCoords(uv);
  }
  e.StripTexture->SetInputData(e.StripImage);
  e.StripTexture->InterpolateOff();
  e.StripTexture->RepeatOff();
  e.StripMapper->SetInputData(e.StripQuad);
  e.StripActor->SetMapper(e.StripMapper);
  e.StripActor->SetTexture(e.StripTexture);
  e.StripActor->SetPosition(0.0, 0.0);
  e.StripActor->SetLayerNumber(0);
  e.StripActor->SetVisibility(false);
  e.Overlay->AddActor2D(e.StripActor);
  {
    vtkNew<vtkPoints> line, box;
    line->SetNumberOfPoints(2);
    box->SetNumberOfPoints(4);
    for (vtkIdType i = 0; i < 4; ++i)
    {
      box->SetPoint(i, 0.0, 0.0, 0.0);
      if (i < 2)
      {
        line->SetPoint(i, 0.0, 0.0, 0.0);
      }
    }
    vtkNew<vtkCellArray> lines, quads;
    const vtkIdType segment[2] = { 0, 1 }, quad[4] = { 0, 1, 2, 3 };
    lines->InsertNextCell(2, segment);
    quads->InsertNextCell(4, quad);
    e.CursorLine->SetPoints(line);
    e.CursorLine->SetLines(lines);
    e.SelectionBox->SetPoints(box);
    e.SelectionBox->SetPolys(quads);
  }
  // The same look as vtkMocapTimeMarks' cursor and selection.
  vtkNew<vtkPolyDataMapper2D> cursorMapper, selectionMapper;
  cursorMapper->SetInputData(e.CursorLine);
  selectionMapper->SetInputData(e.SelectionBox);
  e.CursorActor->SetMapper(cursorMapper);
  e.CursorActor->GetProperty()->SetColor(170 / 255.0, 0.0, 0.0);
  e.CursorActor->GetProperty()->SetLineWidth(2.5f);
  e.CursorActor->SetLayerNumber(2);
  e.SelectionActor->SetMapper(selectionMapper);
  e.SelectionActor->GetProperty()->SetColor(40 / 255.0, 110 / 255.0, 220 / 255.0);
  e.SelectionActor->GetProperty()->SetOpacity(70 / 255.0);
  e.SelectionActor->SetLayerNumber(1);
  e.Overlay->AddActor2D(e.SelectionActor);
  e.Overlay->AddActor2D(e.CursorActor);

  e.Status->GetTextProperty()->SetFontSize(14);
  e.Status->GetTextProperty()->SetColor(0.1, 0.1, 0.1);
  e.Status->SetDisplayPosition(10, 8);
  e.Overlay->AddActor2D(e.Status);
  e.Message->GetTextProperty()->SetFontSize(14);
  e.Message->GetTextProperty()->SetColor(0.55, 0.0, 0.0);
  e.Message->SetDisplayPosition(10, static_cast<int>(0.4 * H) - 22);
  e.Overlay->AddActor2D(e.Message);
  e.Help->SetInput(HelpText);
  e.Help->GetTextProperty()->SetFontSize(14);
  e.Help->GetTextProperty()->SetFontFamilyToCourier();
  e.Help->GetTextProperty()->SetColor(0.1, 0.1, 0.1);
  e.Help->GetTextProperty()->SetBackgroundColor(1.0, 1.0, 0.85);
  e.Help->GetTextProperty()->SetBackgroundOpacity(0.9);
  e.Help->GetTextProperty()->SetVerticalJustificationToTop();
  e.Help->SetDisplayPosition(10, H - 10);
  e.Help->VisibilityOff();
  e.Scene3D->AddActor2D(e.Help);
  vtkNew<vtkTextActor> hint;
  hint->SetInput("h: keys");
  hint->GetTextProperty()->SetFontSize(13);
  hint->GetTextProperty()->SetColor(0.4, 0.4, 0.4);
  hint->SetDisplayPosition(W - 80, H - 24);
  e.Scene3D->AddActor2D(hint);

  e.SliderRep->GetPoint1Coordinate()->SetCoordinateSystemToNormalizedDisplay();
  e.SliderRep->GetPoint1Coordinate()->SetValue(0.086, 0.07);
  e.SliderRep->GetPoint2Coordinate()->SetCoordinateSystemToNormalizedDisplay();
  e.SliderRep->GetPoint2Coordinate()->SetValue(0.867, 0.07);
  e.SliderRep->SetSliderLength(0.015);
  e.SliderRep->SetSliderWidth(0.025);
  e.SliderRep->SetTubeWidth(0.006);
  e.SliderRep->SetEndCapLength(0.005);
  e.SliderRep->ShowSliderLabelOff();
  e.SliderRep->GetTubeProperty()->SetColor(0.6, 0.6, 0.6);
  e.SliderRep->GetSliderProperty()->SetColor(0.67, 0.0, 0.0);
  e.SliderRep->GetCapProperty()->SetColor(0.4, 0.4, 0.4);
}

// The editor's own connection to the X display, opened before the window's first render and
// given to the window (which then leaves it open), closed at the end. The window used to open
// the display only after the take had been read; now it opens it at once, just after
// EnsureDisplay's probe has closed the server's only client, and a server started without
// -noreset (xvfb-run's) refuses connections while it resets: so retry for up to 5 s.
struct OpenDisplay
{
  _XDisplay* Connection = nullptr;
  vtkRenderWindow* Window = nullptr;
  OpenDisplay(vtkRenderWindow* window, bool offScreen)
    : Window(window)
  {
    for (int attempt = 0; attempt < 100 && !this->Connection; ++attempt)
    {
      this->Connection = XOpenDisplay(nullptr);
      if (!this->Connection)
      {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
      }
    }
    if (this->Connection)
    {
      window->SetDisplayId(this->Connection);
    }
    else if (!offScreen)
    {
      throw mocap::app::InputError("cannot open the X display");
    }
  }
  ~OpenDisplay()
  {
    if (this->Connection)
    {
      this->Window->Finalize();
      XCloseDisplay(this->Connection);
    }
  }
  OpenDisplay(const OpenDisplay&) = delete;
  OpenDisplay& operator=(const OpenDisplay&) = delete;
};

// The preview has arrived (main thread): show it, navigable but not editable.
void ShowPreview(Editor& e)
{
  e.Previewing = true;
  e.PreviewStride = e.Load.PreviewStride;
  e.ShowTake(e.Load.Preview);
  e.View->PlaceCamera(e.Scene3D, 0, e.Take, 0.9);
  e.SetTime(e.Start());
  e.Prepare();
}

// The take has been read (main thread, the reading thread joined): hand it to the edit list
// and show it, at the preview's time and camera when there was one. False with e.Load.Error
// when it could not be read or edited.
bool Arrive(Editor& e)
{
  const auto arrived = std::chrono::steady_clock::now();
  Loader& load = e.Load;
  if (load.ReadOk && !e.Edits->SetSource(load.Read.Take, load.Read.Analog))
  {
    load.ReadOk = false;
    load.Error = e.Input + ": " + e.Edits->GetLastError();
  }
  if (!load.ReadOk)
  {
    return false;
  }
  e.Format = load.Read.Format;
  load.Read = mocap::app::LoadedTake(); // the edit list holds the take now
  load.Preview = nullptr;
  const bool previewed = e.Previewing;
  e.Previewing = false;
  e.Loaded = true;
  e.Message->SetInput("");
  e.Take = e.Edits->GetOutput();
  if (!previewed)
  {
    e.Time = vtkMocapTake::GetStartTime(e.Take);
  }
  e.TakeChanged();
  if (!previewed)
  {
    e.View->PlaceCamera(e.Scene3D, 0, e.Take, 0.9);
  }
  e.SetTime(e.Time);
  if (!e.HasIndex)
  {
    e.Say("no motion index for this take (no body map casts its joints; --body-map FILE)");
  }
  e.Prepare();
  e.ArriveSeconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - arrived).count();
  return true;
}

// Main thread, often (the interactor's repeating timer, or the batch loop): the reading's
// progress on the message line, the preview and then the take when they are there. Returns
// true when the window should be drawn again; `done` when the reading is over (Failed: it
// failed, with the reason in e.Load.Error).
bool Poll(Editor& e, bool& done)
{
  done = e.Loaded || e.Failed;
  if (done)
  {
    return false;
  }
  const int stage = e.Load.Stage.load();
  bool changed = false;
  if (stage >= 1 && e.Load.Preview && !e.Previewing)
  {
    ShowPreview(e);
    e.Window->Render(); // before the whole read goes on (Loader::Hold)
  }
  if (stage >= 1 && !e.EventsWhileReading)
  {
    e.Load.Hold = false;
  }
  if (stage == 2)
  {
    e.Load.Join();
    done = true;
    e.Failed = !Arrive(e);
    return !e.Failed;
  }
  const int percent = static_cast<int>(100.0 * e.Load.Progress.load() + 0.5);
  std::string text = "reading " + e.Input + " ... " + std::to_string(percent) + " %";
  if (e.Previewing)
  {
    text += "  (1 frame in " + std::to_string(e.PreviewStride) +
      " shown meanwhile; edits once it is read)";
  }
  if (text != e.Message->GetInput())
  {
    e.Message->SetInput(text.c_str());
    changed = true;
  }
  return changed;
}
} // namespace

int main(int argc, char** argv)
{
  CLI::App cli("The motion editor: a 3-D body view, the motion index strip as a timeline (drag "
               "to select, the cursor follows playback), a time slider, keys for cut, copy, "
               "paste at the cursor, fill the selection, undo, redo, play and save; h shows "
               "the keys.",
    "mocap-editor");
  Editor e;
  std::string size = "1280x800", play, playLoading, screenshot, bodyMap;
  vtkIdType previewFrames = 20000;
  mocap::app::ReadOptions options;
  bool quit = false;
  int scrub = 0;
  cli.add_option("FILE", e.Input, "the take to edit (.bvh, .c3d, .trc, .h5, ...)")->required();
  cli.add_option("-o,--output", e.Output,
    "where s saves (default FILE's name with -edited before the extension)");
  cli.add_flag("--overwrite", e.Overwrite, "allow s to save over FILE itself");
  cli.add_option("--size", size, "window size WIDTHxHEIGHT (default 1280x800)");
  cli.add_option("--play", play,
    "replay recorded interaction (a vtkInteractorEventRecorder log), then exit");
  cli.add_option("--play-loading", playLoading,
    "with --play: replay this log first, while the take is still being read (after its "
    "preview, if any), then wait for the take");
  cli.add_option("--preview-frames", previewFrames,
    "a .h5 take of more than twice N frames is first shown as every k-th frame, about N "
    "frames, while the whole take is read (default 20000; 0: no preview)")
    ->check(CLI::Range(static_cast<vtkIdType>(0), static_cast<vtkIdType>(1) << 40));
  cli.add_option("--screenshot", screenshot, "with --play: write the window as PNG at the end");
  cli.add_flag("--quit", quit, "open, draw once and exit (for timing)");
  cli.add_option("--scrub", scrub,
    "with --quit: then draw this many times spread over the take and report frames per second")
    ->check(CLI::Range(0, 1000000));
  cli.add_option("--body-map", bodyMap, "a JSON body map for the index");
  cli.add_option("--file-units", options.FileUnits, "the length unit of a BVH file");
  return mocap::app::Run(cli, argc, argv, [&] {
    {
      int w = 0, h = 0;
      char x = 0;
      std::istringstream in(size);
      if (!(in >> w >> x >> h) || w < 400 || h < 300 || w > 8192 || h > 8192)
      {
        throw mocap::app::UsageError("--size must be WIDTHxHEIGHT, at least 400x300: " + size);
      }
      e.Width = w;
      e.Height = h;
    }
    if (!e.Output.empty() && e.Output == e.Input && !e.Overwrite)
    {
      throw mocap::app::UsageError("-o is the input file; add --overwrite to save over it");
    }
    if (!e.Output.empty() && mocap::app::Extension(e.Output).empty())
    {
      throw mocap::app::UsageError("-o needs an extension (.bvh, .c3d, .trc, .h5, .csv)");
    }
    auto readLog = [](const std::string& path)
    {
      std::ifstream in(path);
      if (!in)
      {
        throw mocap::app::InputError("cannot read the event log " + path);
      }
      std::stringstream all;
      all << in.rdbuf();
      return all.str();
    };
    if (!playLoading.empty() && play.empty())
    {
      throw mocap::app::UsageError("--play-loading needs --play (the events once it is read)");
    }
    const std::string playText = play.empty() ? "" : readLog(play);
    // Never empty when given: EventsWhileReading below holds the reading thread for it.
    const std::string playLoadingText =
      playLoading.empty() ? "" : readLog(playLoading) + "\n";
    const auto opened = std::chrono::steady_clock::now();
    if (!bodyMap.empty() && !e.Map->ReadJSONFile(bodyMap.c_str()))
    {
      throw mocap::app::InputError(mocap::app::LastVTKError());
    }
    // Headless replays and timing runs may start a private X server; a session needs one.
    const bool batch = !play.empty() || quit;
    const std::string display = mocap::app::EnsureDisplay(batch, e.Width, e.Height);
    if (!display.empty())
    {
      throw mocap::app::InputError(display);
    }
    e.Window->SetOffScreenRendering(batch ? 1 : 0);
    const OpenDisplay connection(e.Window, batch != 0);
    const double displaySeconds = SecondsSince(opened);
    // The take, on a thread of its own (Loader), a long .h5 take's preview first: started
    // once the display is there, so that the preview is read while the window is made (the
    // whole read waits until the window is up: Loader::Hold).
    e.Load.Path = e.Input;
    e.Load.Options = options;
    e.Load.PreviewFrames = previewFrames;
    e.EventsWhileReading = !playLoadingText.empty();
    e.Load.Start();
    Build(e);
    e.Say("reading " + e.Input + " ...");
    e.Window->Render(); // the window is up (and its display open) before the interactor
    vtkNew<vtkRenderWindowInteractor> interactor;
    interactor->SetRenderWindow(e.Window);
    vtkNew<EditorStyle> style;
    style->E = &e;
    interactor->SetInteractorStyle(style);
    interactor->Initialize();
    e.Slider->SetInteractor(interactor);
    e.Slider->SetRepresentation(e.SliderRep);
    e.Slider->SetAnimationModeToJump();
    e.Slider->EnabledOn();
    vtkNew<vtkCallbackCommand> onSlide;
    onSlide->SetClientData(&e);
    onSlide->SetCallback([](vtkObject*, unsigned long, void* data, void*) {
      auto* editor = static_cast<Editor*>(data);
      if (editor->Loaded || editor->Previewing)
      {
        editor->SetTime(editor->SliderRep->GetValue());
      }
    });
    e.Slider->AddObserver(vtkCommand::InteractionEvent, onSlide);
    e.Window->Render();
    const double shownSeconds = SecondsSince(opened);
    const double shownCPU = CPUSeconds();
    double previewSeconds = -1.0, previewCPU = -1.0;
    if (batch)
    {
      bool done = false;
      while (true)
      {
        const bool draw = Poll(e, done);
        if (e.Previewing && previewSeconds < 0.0)
        {
          previewSeconds = SecondsSince(opened); // drawn by Poll
          previewCPU = CPUSeconds();
        }
        if (e.Load.Stage.load() >= 1 && e.EventsWhileReading)
        {
          // --play-loading: these events while the take is still being read.
          vtkNew<vtkInteractorEventRecorder> recorder;
          recorder->SetInteractor(interactor);
          recorder->ReadFromInputStringOn();
          recorder->SetInputString(playLoadingText.c_str());
          recorder->Play();
          e.UpdateStatus();
          std::printf("while reading (%s): %s\n",
            e.Previewing ? ("preview, 1 frame in " + std::to_string(e.PreviewStride)).c_str()
                         : "no preview",
            e.Status->GetInput());
          e.EventsWhileReading = false;
          e.Load.Hold = false;
        }
        if (done)
        {
          break;
        }
        if (draw)
        {
          e.Window->Render();
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
      }
      if (e.Failed)
      {
        throw mocap::app::InputError(e.Load.Error);
      }
    }
    const double readSeconds = SecondsSince(opened);
    const double readCPU = CPUSeconds();
    if (batch)
    {
      e.Window->Render();
    }
    const double openSeconds = SecondsSince(opened);
    if (quit)
    {
      std::printf("window shown in %.3f s (display ready %.3f); ", shownSeconds, displaySeconds);
      if (previewSeconds >= 0.0)
      {
        std::printf("preview (1 frame in %d) shown in %.3f s; ", e.Load.PreviewStride,
          previewSeconds);
      }
      std::printf("%s (%lld frames) read and editable in %.3f s (of which edit list, index "
                  "and views %.3f; then first render %.3f)\n",
        e.Input.c_str(), static_cast<long long>(e.Frames()), readSeconds, e.ArriveSeconds,
        openSeconds - readSeconds);
      std::printf("cpu (this process, all threads): %.3f s to the window, ", shownCPU);
      if (previewCPU >= 0.0)
      {
        std::printf("%.3f s to the preview, ", previewCPU);
      }
      std::printf("%.3f s to editable, %.3f s with the first render\n", readCPU, CPUSeconds());
    }
    if (quit)
    {
      if (scrub > 0)
      {
        // What a drag along the slider does: a new time, the skeleton, the cursor, a render.
        const auto t0 = std::chrono::steady_clock::now();
        const double c0 = CPUSeconds();
        double drawing = 0.0;
        for (int i = 0; i < scrub; ++i)
        {
          e.SetTime(e.Start() + (e.End() - e.Start()) * (i + 0.5) / scrub);
          e.Prepare();
          const auto t1 = std::chrono::steady_clock::now();
          e.Window->Render();
          drawing += SecondsSince(t1);
        }
        const double seconds = SecondsSince(t0);
        std::printf("scrubbed %d times in %.3f s: %.1f frames per second (render %.1f %%; "
                    "cpu %.2f ms a step)\n",
          scrub, seconds, scrub / seconds, 100.0 * drawing / seconds,
          1000.0 * (CPUSeconds() - c0) / scrub);
      }
      return;
    }
    if (batch)
    {
      vtkNew<vtkInteractorEventRecorder> recorder;
      recorder->SetInteractor(interactor);
      recorder->ReadFromInputStringOn();
      recorder->SetInputString(playText.c_str());
      recorder->Play();
      e.Prepare();
      e.Window->Render();
      if (!screenshot.empty())
      {
        const std::string why = vtkMocapChartExport::Write(e.Window, screenshot);
        if (!why.empty())
        {
          throw mocap::app::InputError(why);
        }
      }
      std::printf("edits %d, saves %d, frames %lld\n", e.Edits->GetNumberOfSteps(), e.Saves,
        static_cast<long long>(e.Frames()));
      return;
    }
    interactor->CreateRepeatingTimer(33); // playback, and Poll while the take is read
    interactor->Start();
    e.Load.Join();
    if (e.Failed)
    {
      throw mocap::app::InputError(e.Load.Error);
    }
  });
}
