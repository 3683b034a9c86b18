/**
 * @class   vtkMocapFrameRangeFilter
 * @brief   Base of the edit filters that act on one range of frames of one take
 *          (vtkMocapExtractFrames, vtkMocapRemoveFrames).
 *
 * Settings: the range [Begin, End): frames from 0, or seconds of the take's own time when
 * RangeInSeconds is on. End < 0 (the default) means the end of the take. Begin default 0.
 *
 * A subclass says what the range does to the take's information (OutputInformation) and to the
 * take itself (EditRange); this class resolves the range, once from the input's information
 * keys in RequestInformation and once from the take in Edit, with the same rules.
 */
#ifndef vtkMocapFrameRangeFilter_h
#define vtkMocapFrameRangeFilter_h

#include "MocapVTKFiltersEditingModule.h" // for export macro
#include "vtkMocapEditFilter.h"

namespace mocap
{
namespace edit
{
struct FrameRange;
struct TakeInfo;
}
}

class MOCAPVTKFILTERSEDITING_EXPORT vtkMocapFrameRangeFilter : public vtkMocapEditFilter
{
public:
  vtkTypeMacro(vtkMocapFrameRangeFilter, vtkMocapEditFilter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The range [Begin, End): frames from 0, or seconds of the take's own time when
  /// RangeInSeconds is on. End < 0 (the default) means the end of the take. Begin default 0.
  vtkSetMacro(Begin, double);
  vtkGetMacro(Begin, double);
  vtkSetMacro(End, double);
  vtkGetMacro(End, double);
  vtkSetMacro(RangeInSeconds, bool);
  vtkGetMacro(RangeInSeconds, bool);
  vtkBooleanMacro(RangeInSeconds, bool);
  ///@}

protected:
  vtkMocapFrameRangeFilter();
  ~vtkMocapFrameRangeFilter() override;

  int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,
                         vtkInformationVector* outputVector) override;
  bool Edit(const std::vector<mocap::edit::Clip>& inputs, mocap::edit::Clip& output,
            mocap::edit::EditReport& report, std::string& error) override;

  /// The output's information from the input's and the range; false when the range cannot
  /// be applied (the output then publishes no take information).
  virtual bool OutputInformation(const mocap::edit::FrameRange& range,
                                 mocap::edit::TakeInfo& info) = 0;
  /// The edit of `input` over `range` (already checked against the take).
  virtual bool EditRange(const mocap::edit::Clip& input, const mocap::edit::FrameRange& range,
                         mocap::edit::Clip& output, mocap::edit::EditReport& report,
                         std::string& error) = 0;

  double Begin = 0.0;
  double End = -1.0;
  bool RangeInSeconds = false;

private:
  vtkMocapFrameRangeFilter(const vtkMocapFrameRangeFilter&) = delete;
  void operator=(const vtkMocapFrameRangeFilter&) = delete;
};

#endif
