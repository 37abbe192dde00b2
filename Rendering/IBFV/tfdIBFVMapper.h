/**
 * @class   tfdIBFVMapper
 * @brief   draws a planar tensor field as an animated IBFV texture with OpenGL
 *
 * The OpenGL counterpart of tfdIBFVImage, with the same parameters and the same algorithm
 * (paper 1, section V; Filters/Core/IBFV.h): two images, advected along the sign-resolved
 * vector fields V_x and V_y of the major (or minor) eigenvector (eq. 3-4), are kept in floating
 * point textures of Size[0] x Size[1] texels over the input's bounds and advanced on the GPU by
 * StepsPerFrame steps at every render (the first render also runs WarmUpFrames frames), each a
 * full-screen pass into a framebuffer object. The surface's colour (the actor's colour, or the
 * scalar colours through the lookup table: the anisotropy or the field's own colours) is then
 * multiplied by I = I_x cos^2 theta + I_y sin^2 theta. An unlit, opaque surface coloured by the
 * actor or by point colours is drawn as a proxy, one rectangle over the input's bounds, its
 * colours (and which texels lie on the mesh) baked once into a texture, so that a frame costs
 * the same whatever the number of triangles; otherwise (lighting, translucency, wireframe, cell
 * colours, picking) the surface's own triangles are drawn with the texture. GetDrewProxy says
 * which.
 *
 * The arithmetic of the set-up (the sampled eigenvectors, eq. 3-4's step field and blend weight,
 * the noise and the images' start) comes from the core (tfd::MakeIBFVSetUp in
 * Filters/Core/IBFV/IBFV.h), the same function the CPU simulation calls; the mapper only moves
 * it into textures and runs the steps in GLSL.
 *
 * The texture lives on the field, not on the screen, so resizing the window, zooming and
 * panning show the same picture; the texture's resolution is Size, not the window's.
 *
 * Input: a planar vtkPolyData of triangles with point tensors (the active ones by default; 9 or
 * 6 components). A surface in 3D (tangent tensors, docs/arrays.md) is drawn in screen space
 * instead, per frame, as paper 1 does after van Wijk's IBFVS (Filters/Core/IBFV/SurfaceIBFV.h):
 * the projected eigenvector field advects the images over the renderer's viewport, and the
 * surface, shaded as usual, is multiplied by their picture; Size does not apply there. For a vtkImageData field, pass it through vtkDataSetSurfaceFilter and
 * vtkTriangleFilter. A field without tensors, bad tensors or parameters are errors and nothing is
 * drawn. IsSupported says whether a render window can run the mapper (floating point colour
 * attachments to framebuffer objects); a surface with ComputeOnCPU needs none.
 */
#ifndef tfdIBFVMapper_h
#define tfdIBFVMapper_h

#include "tfdRenderingIBFVModule.h" // for export macro
#include "vtkOpenGLPolyDataMapper.h"

#include <memory> // for std::unique_ptr

class vtkRenderWindow;
class vtkUnsignedCharArray;

class TFDRENDERINGIBFV_EXPORT tfdIBFVMapper : public vtkOpenGLPolyDataMapper
{
public:
  static tfdIBFVMapper* New();
  vtkTypeMacro(tfdIBFVMapper, vtkOpenGLPolyDataMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Texture size in texels (width, height) over the input's bounds, each in [2, 16384].
   * Default 512 x 512.
   */
  vtkSetVector2Macro(Size, int);
  vtkGetVector2Macro(Size, int);
  ///@}

  ///@{
  /**
   * The algorithm's parameters, with tfdIBFVImage's meaning and defaults: NoiseResolution 64,
   * NoiseCellSize 2, NumberOfPatterns 32, Seed 1, AdvectionStep 2, BlendAlpha 0.1,
   * StepsPerFrame 1, WarmUpFrames 50, MinorField off, Contrast 2, Brightness 0.5, Margin -1
   * (automatic: the textures reach Margin texels beyond the bounds, so streaks cross the
   * domain's edges formed).
   */
  vtkSetMacro(NoiseResolution, int);
  vtkGetMacro(NoiseResolution, int);
  vtkSetMacro(NoiseCellSize, int);
  vtkGetMacro(NoiseCellSize, int);
  vtkSetMacro(NumberOfPatterns, int);
  vtkGetMacro(NumberOfPatterns, int);
  vtkSetMacro(Seed, unsigned int);
  vtkGetMacro(Seed, unsigned int);
  vtkSetMacro(AdvectionStep, double);
  vtkGetMacro(AdvectionStep, double);
  vtkSetMacro(BlendAlpha, double);
  vtkGetMacro(BlendAlpha, double);
  vtkSetMacro(StepsPerFrame, int);
  vtkGetMacro(StepsPerFrame, int);
  vtkSetMacro(WarmUpFrames, int);
  vtkGetMacro(WarmUpFrames, int);
  vtkSetMacro(MinorField, bool);
  vtkGetMacro(MinorField, bool);
  vtkBooleanMacro(MinorField, bool);
  vtkSetMacro(Contrast, double);
  vtkGetMacro(Contrast, double);
  vtkSetMacro(Brightness, double);
  vtkGetMacro(Brightness, double);
  vtkSetMacro(Margin, int);
  vtkGetMacro(Margin, int);
  ///@}

  ///@{
  /**
   * Animate: advance the texture at every render. Default on; off holds the current frame.
   */
  vtkSetMacro(Animate, bool);
  vtkGetMacro(Animate, bool);
  vtkBooleanMacro(Animate, bool);
  ///@}

  ///@{
  /**
   * Surfaces only: compute the picture on the CPU (tfd::IBFVSurfaceSimulation, the same frames
   * and the same picture within the tolerance docs/ibfv.md states) and upload it every frame
   * as an 8-bit texture, which the surface is drawn with as usual: for OpenGL contexts without
   * floating point render targets, and for tests. Default off. A planar input ignores it (its
   * CPU path is tfdIBFVImage).
   */
  vtkSetMacro(ComputeOnCPU, bool);
  vtkGetMacro(ComputeOnCPU, bool);
  vtkBooleanMacro(ComputeOnCPU, bool);
  ///@}

  /**
   * Frames run so far, counted after the warm-up (-1 before the first render).
   */
  long long GetFrame() const;

  /**
   * Whether the last render drew the domain's proxy (one rectangle over the bounds, the
   * surface's colours baked into a texture) rather than the surface's triangles. The proxy is
   * drawn when the actor is unlit, opaque, a surface without edges or texture, coloured by the
   * actor or by point colours, and not being picked; otherwise the triangles are.
   */
  bool GetDrewProxy() const;

  /**
   * Whether window can run the mapper: an OpenGL render window that can render into floating
   * point textures. Makes window's context current; the window must have been rendered once.
   */
  static bool IsSupported(vtkRenderWindow* window);

  void RenderPiece(vtkRenderer* ren, vtkActor* act) override;
  void ReleaseGraphicsResources(vtkWindow* window) override;

protected:
  tfdIBFVMapper();
  ~tfdIBFVMapper() override;

  void ReplaceShaderValues(
    std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren, vtkActor* act) override;
  void SetMapperShaderParameters(vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* act) override;
  void RenderPieceFinish(vtkRenderer* ren, vtkActor* act) override;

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
  bool MinorField = false;
  double Contrast = 0.0;
  double Brightness = 0.0;
  int Margin = 0;
  bool Animate = true;
  bool ComputeOnCPU = false;

private:
  tfdIBFVMapper(const tfdIBFVMapper&) = delete;
  void operator=(const tfdIBFVMapper&) = delete;

  struct Internals; // the GL objects and what they were built from
  std::unique_ptr<Internals> GL;
  // Builds (when the field or parameters changed) and advances the textures; false if nothing
  // can be drawn.
  bool PrepareTextures(vtkRenderer* ren);
  // The proxy: the point colours it bakes (nullptr: none) and whether it can be drawn at all;
  // the baked texture; the draw (false: draw the triangles instead).
  vtkUnsignedCharArray* ProxyColours(vtkActor* act, bool& possible);
  bool BakeColours(vtkUnsignedCharArray* colours);
  bool DrawProxy(vtkRenderer* ren, vtkActor* act);
  // A surface input (points not all in one plane): IBFV in screen space (tfdIBFVSurfacePass).
  void RenderSurface(vtkRenderer* ren, vtkActor* act);
};

#endif
