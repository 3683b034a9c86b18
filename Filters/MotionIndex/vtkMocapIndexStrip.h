/**
 * @class   vtkMocapIndexStrip
 * @brief   Makes a motion index (or a differentiated one) into a picture ready for vtkPNGWriter.
 *
 * What goes in: an F x R x 1 index image (vtkMocapMotionIndex, vtkMocapIndexDerivative).
 *
 * What comes out: an RGB image W x (R * RowHeight) x 1 of unsigned char (`Colour`, the active
 * scalars), spacing 1, origin 0, one pixel column per frame (W = F), or, when F > TargetWidth
 * > 0, W = TargetWidth columns, each the bin of frames [floor(c F / W), floor((c + 1) F / W)),
 * coloured by the frame of largest |value| in the bin (the index's ValueArray: the angle, D,
 * velocity or acceleration), so a short event is not averaged away; a bin with no value is grey.
 * The first row (RightHand by default) is at the top of the picture, as in the paper, i.e. at
 * the largest y. No OpenGL is involved. Field data `RowNames` and `FramesPerColumn` (F / W).
 *
 * Events: when the index carries the take's events (field data EventTimes, EventLabels,
 * EventContexts, e.g. a C3D's foot strikes and foot offs), each is a thin black tick, one pixel
 * column at its frame over the top quarter of each row band (at least one pixel), on the rows
 * of its side when its context is Left or Right, else on every row.
 *
 * Settings:
 * - RowHeight (pixels, default 8).
 * - TargetWidth (pixels, default 0 = no binning: one pixel per frame).
 * - EventTicks (default on): draw the events' ticks.
 */
#ifndef vtkMocapIndexStrip_h
#define vtkMocapIndexStrip_h

#include "MocapVTKFiltersMotionIndexModule.h" // for export macro
#include "vtkImageAlgorithm.h"

class MOCAPVTKFILTERSMOTIONINDEX_EXPORT vtkMocapIndexStrip : public vtkImageAlgorithm
{
public:
  static vtkMocapIndexStrip* New();
  vtkTypeMacro(vtkMocapIndexStrip, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  vtkSetClampMacro(RowHeight, int, 1, 4096);
  vtkGetMacro(RowHeight, int);
  vtkSetClampMacro(TargetWidth, int, 0, 1 << 24);
  vtkGetMacro(TargetWidth, int);
  vtkSetMacro(EventTicks, vtkTypeBool);
  vtkGetMacro(EventTicks, vtkTypeBool);
  vtkBooleanMacro(EventTicks, vtkTypeBool);
  ///@}

protected:
  vtkMocapIndexStrip() = default;
  ~vtkMocapIndexStrip() override = default;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int RowHeight = 8;
  int TargetWidth = 0;
  vtkTypeBool EventTicks = 1;

private:
  vtkMocapIndexStrip(const vtkMocapIndexStrip&) = delete;
  void operator=(const vtkMocapIndexStrip&) = delete;
};

#endif
