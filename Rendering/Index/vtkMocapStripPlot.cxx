#include "vtkMocapStripPlot.h"

#include "vtkContext2D.h"
#include "vtkImageData.h"
#include "vtkObjectFactory.h"
#include "vtkRect.h"

vtkStandardNewMacro(vtkMocapStripPlot);

vtkMocapStripPlot::~vtkMocapStripPlot()
{
  this->SetImage(nullptr);
}

void vtkMocapStripPlot::SetImage(vtkImageData* image)
{
  if (this->Image == image)
  {
    return;
  }
  if (this->Image)
  {
    this->Image->UnRegister(this);
  }
  this->Image = image;
  if (this->Image)
  {
    this->Image->Register(this);
  }
  this->Modified();
}

void vtkMocapStripPlot::GetBounds(double bounds[4])
{
  for (int i = 0; i < 4; ++i)
  {
    bounds[i] = this->Rectangle[i];
  }
}

bool vtkMocapStripPlot::Paint(vtkContext2D* painter)
{
  if (!this->Image || this->Image->GetNumberOfPoints() == 0)
  {
    return true;
  }
  const vtkRectf rect(static_cast<float>(this->Rectangle[0]),
    static_cast<float>(this->Rectangle[2]),
    static_cast<float>(this->Rectangle[1] - this->Rectangle[0]),
    static_cast<float>(this->Rectangle[3] - this->Rectangle[2]));
  painter->DrawImage(rect, this->Image);
  return true;
}

void vtkMocapStripPlot::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Rectangle: " << this->Rectangle[0] << " " << this->Rectangle[1] << " "
     << this->Rectangle[2] << " " << this->Rectangle[3] << "\n";
}
