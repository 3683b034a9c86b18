// A checked view of a motion index (vtkImageData) for the index filters and programs, like
// mocap::TakeView for takes: Bind() checks once that the image is an index (F x R x 1 points,
// a 3-component uint8 `Colour`, the double array named by `ValueArray`, `RowNames`) and then
// every accessor is safe.
#ifndef MocapIndexView_h
#define MocapIndexView_h

#include "MocapIndexArrays.h"
#include "MocapVTKFiltersMotionIndexModule.h" // for export macro

#include <cstdint>
#include <string>
#include <vector>

class vtkImageData;
class vtkFieldData;

namespace mocap
{
namespace index
{
/// An event of the take (e.g. a C3D foot strike) at the index frame nearest its time.
struct IndexEvent
{
  long long Frame = 0;
  double Time = 0.0;
  std::string Label;
  std::string Context; ///< "Left", "Right", "General" or ""
};

class MOCAPVTKFILTERSMOTIONINDEX_EXPORT IndexView
{
public:
  /// What a consumer needs of an index.
  enum Needs
  {
    ColoursAndValues, ///< `Colour` and the `ValueArray` values (strips, derivatives)
    AnglesOnly        ///< only the `Angle` values (key frames)
  };

  /**
   * Check `image` and bind to it. On failure returns false and sets `error` ("input is not a
   * motion index: ..."). An index with no rows or frames is accepted only if `allowEmpty`.
   */
  bool Bind(vtkImageData* image, std::string& error, Needs needs = ColoursAndValues,
    bool allowEmpty = false);

  long long Frames() const { return this->NumberOfFrames; }
  int Rows() const { return this->NumberOfRows; }
  /// Row r, frame f is point r * Frames() + f.
  long long Index(long long frame, int row) const { return row * this->NumberOfFrames + frame; }

  /// nullptr only for an AnglesOnly view of an image without colours.
  const std::uint8_t* Colours() const { return this->ColourData; }
  /// The values named by `ValueArray` (the angles of an index, D or a derivative); for an
  /// AnglesOnly view of an image without `ValueArray`, the angles.
  const double* Values() const { return this->ValueData; }
  const std::string& ValueName() const { return this->ValueArrayName; }
  /// The `Angle` array, or nullptr (a derivative keeps it beside its own values).
  const double* Angles() const { return this->AngleData; }

  /// `RowNames` (empty names when the image has none).
  const std::vector<std::string>& RowNames() const { return this->Names; }
  int DerivativeOrder() const { return this->Order; }
  /// Field `FrameRate`, else 1 / x spacing; 0 when neither is positive.
  double FrameRate() const { return this->Rate; }
  /// The x origin: the time of frame 0 in seconds.
  double StartTime() const { return this->Start; }
  double FrameTime(long long frame) const
  {
    return this->Rate > 0.0 ? this->Start + frame / this->Rate : this->Start;
  }
  vtkFieldData* FieldData() const { return this->Fields; }

  /// The take's events (field data EventTimes, EventLabels, EventContexts) that fall within
  /// the index, each at its nearest frame, in time order.
  std::vector<IndexEvent> Events() const;

private:
  long long NumberOfFrames = 0;
  int NumberOfRows = 0;
  const std::uint8_t* ColourData = nullptr;
  const double* ValueData = nullptr;
  const double* AngleData = nullptr;
  std::string ValueArrayName;
  std::vector<std::string> Names;
  int Order = 0;
  double Rate = 0.0;
  double Start = 0.0;
  vtkFieldData* Fields = nullptr;
};
} // namespace index
} // namespace mocap

#endif
