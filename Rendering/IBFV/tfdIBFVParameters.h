// tfdIBFVParameters: the algorithm parameters tfdIBFVImage and tfdIBFVMapper share, moved
// between their VTK properties (same names, same defaults) and tfd::IBFVParameters once, here.
#ifndef tfdIBFVParameters_h
#define tfdIBFVParameters_h

#include "IBFV.h"

#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkDataSet.h"
#include "vtkDataSetAttributes.h"
#include "vtkIndent.h"

#include <ostream>
#include <string>

namespace tfd
{

/// The parameters a tfdIBFVImage or tfdIBFVMapper holds.
template <typename Holder>
IBFVParameters IBFVParametersOf(Holder& h)
{
  IBFVParameters p;
  p.noiseResolution = h.GetNoiseResolution();
  p.noiseCellSize = h.GetNoiseCellSize();
  p.numberOfPatterns = h.GetNumberOfPatterns();
  p.seed = h.GetSeed();
  p.advectionStep = h.GetAdvectionStep();
  p.blendAlpha = h.GetBlendAlpha();
  p.stepsPerFrame = h.GetStepsPerFrame();
  p.warmUpFrames = h.GetWarmUpFrames();
  p.minorField = h.GetMinorField();
  p.contrast = h.GetContrast();
  p.brightness = h.GetBrightness();
  p.margin = h.GetMargin();
  return p;
}

/// Sets the holder's properties to p.
template <typename Holder>
void CopyIBFVParameters(const IBFVParameters& p, Holder& h)
{
  h.SetNoiseResolution(p.noiseResolution);
  h.SetNoiseCellSize(p.noiseCellSize);
  h.SetNumberOfPatterns(p.numberOfPatterns);
  h.SetSeed(p.seed);
  h.SetAdvectionStep(p.advectionStep);
  h.SetBlendAlpha(p.blendAlpha);
  h.SetStepsPerFrame(p.stepsPerFrame);
  h.SetWarmUpFrames(p.warmUpFrames);
  h.SetMinorField(p.minorField);
  h.SetContrast(p.contrast);
  h.SetBrightness(p.brightness);
  h.SetMargin(p.margin);
}

/// What both constructors do: the core's defaults, and the active point tensors as the field.
template <typename Holder>
void InitializeIBFVHolder(Holder& h)
{
  CopyIBFVParameters(IBFVParameters(), h);
  h.SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::TENSORS);
}

template <typename Holder>
void PrintIBFVParameters(Holder& h, std::ostream& os, vtkIndent indent)
{
  const IBFVParameters p = IBFVParametersOf(h);
  os << indent << "Size: " << h.GetSize()[0] << " x " << h.GetSize()[1] << "\n";
  os << indent << "NoiseResolution: " << p.noiseResolution << "\n";
  os << indent << "NoiseCellSize: " << p.noiseCellSize << "\n";
  os << indent << "NumberOfPatterns: " << p.numberOfPatterns << "\n";
  os << indent << "Seed: " << p.seed << "\n";
  os << indent << "AdvectionStep: " << p.advectionStep << "\n";
  os << indent << "BlendAlpha: " << p.blendAlpha << "\n";
  os << indent << "StepsPerFrame: " << p.stepsPerFrame << "\n";
  os << indent << "WarmUpFrames: " << p.warmUpFrames << "\n";
  os << indent << "MinorField: " << p.minorField << "\n";
  os << indent << "Contrast: " << p.contrast << "\n";
  os << indent << "Brightness: " << p.brightness << "\n";
  os << indent << "Margin: " << p.margin << "\n";
}

/// What a picture or a texture was made from, to tell whether a later request can continue it.
struct IBFVSource
{
  vtkDataSet* input = nullptr;
  vtkMTimeType inputTime = 0;
  vtkDataArray* tensors = nullptr;
  vtkMTimeType tensorsTime = 0;
  IBFVParameters parameters;
  int size[2] = { 0, 0 };

  bool Same(vtkDataSet* in, vtkDataArray* t, const IBFVParameters& p, const int s[2]) const
  {
    return in && t && this->input == in && this->inputTime == in->GetMTime() &&
      this->tensors == t && this->tensorsTime == t->GetMTime() && this->parameters == p &&
      this->size[0] == s[0] && this->size[1] == s[1];
  }

  void Remember(vtkDataSet* in, vtkDataArray* t, const IBFVParameters& p, const int s[2])
  {
    this->input = in;
    this->inputTime = in->GetMTime();
    this->tensors = t;
    this->tensorsTime = t->GetMTime();
    this->parameters = p;
    this->size[0] = s[0];
    this->size[1] = s[1];
  }
};

/// "" or why a picture or texture size cannot be used.
inline std::string CheckIBFVSize(const int size[2])
{
  if (size[0] < 2 || size[1] < 2 || size[0] > 16384 || size[1] > 16384)
  {
    return "Size must be 2 to 16384 pixels per side, not " + std::to_string(size[0]) + " x " +
      std::to_string(size[1]);
  }
  return {};
}

} // namespace tfd

#endif
