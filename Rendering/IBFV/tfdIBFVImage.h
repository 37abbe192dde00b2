/**
 * @class   tfdIBFVImage
 * @brief   IBFV picture of a planar tensor field as a vtkImageData (CPU reference)
 *
 * Renders the dense, animated texture of paper 1, section V: noise advected along the two
 * sign-resolved vector fields of the major (or minor) eigenvector field, V_x and V_y (eq. 3-4),
 * blended as I = I_x cos^2 theta + I_y sin^2 theta (the algorithm is in Filters/Core/IBFV.h).
 * The picture covers the input's bounds with Size[0] x Size[1] pixels; it is the same for the
 * same input, parameters, seed and frame, on any machine and with any number of threads.
 *
 * Input: a 2D vtkImageData or planar triangle vtkPolyData with point tensors (the active ones by
 * default, 9 or 6 components), linear in each triangle as everywhere in TFD. Output: a
 * vtkImageData of Size[0] x Size[1] points, one per pixel centre, with the point scalars "IBFV":
 * unsigned char grey (1 component), or RGB (3 components) multiplied by the colour of the
 * anisotropy through the LookupTable when ColorByAnisotropy is on. Pixels outside a mesh are 0.
 *
 * Frame f is the picture after WarmUpFrames + f frames. Asking for a later frame with nothing
 * else changed continues the running simulation instead of starting again, so stepping Frame
 * by one animates at the simulation's speed.
 *
 * A field without tensors, bad tensors or geometry, or parameters out of range are errors with
 * an empty output. Progress is reported and AbortExecute honoured between frames.
 */
#ifndef tfdIBFVImage_h
#define tfdIBFVImage_h

#include "tfdRenderingIBFVModule.h" // for export macro
#include "vtkImageAlgorithm.h"

#include <memory> // for std::unique_ptr

class vtkScalarsToColors;

class TFDRENDERINGIBFV_EXPORT tfdIBFVImage : public vtkImageAlgorithm
{
public:
  static tfdIBFVImage* New();
  vtkTypeMacro(tfdIBFVImage, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Picture size in pixels (width, height), each in [2, 16384]. Default 512 x 512. The picture
   * spans the input's bounds, so pixels are square only when Size has the bounds' aspect ratio.
   */
  vtkSetVector2Macro(Size, int);
  vtkGetVector2Macro(Size, int);
  ///@}

  ///@{
  /**
   * Noise patterns: NoiseResolution texels per side (default 64), tiled over the picture with
   * NoiseCellSize pixels per texel (default 2), NumberOfPatterns patterns in one cycle of the
   * animation (default 32), drawn from Seed (default 1).
   */
  vtkSetMacro(NoiseResolution, int);
  vtkGetMacro(NoiseResolution, int);
  vtkSetMacro(NoiseCellSize, int);
  vtkGetMacro(NoiseCellSize, int);
  vtkSetMacro(NumberOfPatterns, int);
  vtkGetMacro(NumberOfPatterns, int);
  vtkSetMacro(Seed, unsigned int);
  vtkGetMacro(Seed, unsigned int);
  ///@}

  ///@{
  /**
   * Advection: each step moves the images AdvectionStep pixels along the field (default 2) and
   * blends in BlendAlpha of fresh noise (default 0.1), so streaks are about
   * AdvectionStep / BlendAlpha pixels long. StepsPerFrame steps make a frame (default 1).
   */
  vtkSetMacro(AdvectionStep, double);
  vtkGetMacro(AdvectionStep, double);
  vtkSetMacro(BlendAlpha, double);
  vtkGetMacro(BlendAlpha, double);
  vtkSetMacro(StepsPerFrame, int);
  vtkGetMacro(StepsPerFrame, int);
  ///@}

  ///@{
  /**
   * Frames run before frame 0, so the streaks have formed. Default 50.
   */
  vtkSetMacro(WarmUpFrames, int);
  vtkGetMacro(WarmUpFrames, int);
  ///@}

  ///@{
  /**
   * The frame to produce, counted after the warm-up. Default 0.
   */
  vtkSetClampMacro(Frame, int, 0, VTK_INT_MAX);
  vtkGetMacro(Frame, int);
  ///@}

  ///@{
  /**
   * Follow the minor eigenvector instead of the major one. Default off.
   */
  vtkSetMacro(MinorField, bool);
  vtkGetMacro(MinorField, bool);
  vtkBooleanMacro(MinorField, bool);
  ///@}

  ///@{
  /**
   * Contrast stretch: value = Brightness + Contrast (I - 1/2), clamped to [0, 1]. Contrast
   * default 2, Brightness (the grey of I = 1/2, in [0, 1]) default 0.5.
   */
  vtkSetMacro(Contrast, double);
  vtkGetMacro(Contrast, double);
  vtkSetMacro(Brightness, double);
  vtkGetMacro(Brightness, double);
  ///@}

  ///@{
  /**
   * Pixels simulated beyond each edge of the picture, so that streaks cross its edges formed
   * instead of starting there: -1 (default) is automatic, two streak lengths
   * (tfd::IBFVAutomaticMargin); 0 none. At most 4096.
   */
  vtkSetMacro(Margin, int);
  vtkGetMacro(Margin, int);
  ///@}

  ///@{
  /**
   * Colour overlay: multiply the texture by the colour of the anisotropy (major minus minor
   * eigenvalue) through LookupTable (default none: a grey-to-white ramp over the anisotropy's
   * range is used). Default off.
   */
  vtkSetMacro(ColorByAnisotropy, bool);
  vtkGetMacro(ColorByAnisotropy, bool);
  vtkBooleanMacro(ColorByAnisotropy, bool);
  virtual void SetLookupTable(vtkScalarsToColors* table);
  vtkGetObjectMacro(LookupTable, vtkScalarsToColors);
  ///@}

  /**
   * Includes the lookup table's modification time.
   */
  vtkMTimeType GetMTime() override;

protected:
  tfdIBFVImage();
  ~tfdIBFVImage() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  // The algorithm's parameters; the constructor takes their defaults from tfd::IBFVParameters.
  int Size[2] = { 512, 512 };
  int NoiseResolution = 0;
  int NoiseCellSize = 0;
  int NumberOfPatterns = 0;
  unsigned int Seed = 0;
  double AdvectionStep = 0.0;
  double BlendAlpha = 0.0;
  int StepsPerFrame = 0;
  int WarmUpFrames = 0;
  int Frame = 0;
  bool MinorField = false;
  double Contrast = 0.0;
  double Brightness = 0.0;
  int Margin = 0;
  bool ColorByAnisotropy = false;
  vtkScalarsToColors* LookupTable = nullptr;

private:
  tfdIBFVImage(const tfdIBFVImage&) = delete;
  void operator=(const tfdIBFVImage&) = delete;

  struct Running; // the simulation kept between executions, and what it was built from
  std::unique_ptr<Running> State;
};

#endif
