// tfdIBFVSurfacePass: how tfdIBFVMapper draws a surface (a vtkPolyData whose points are not all in
// one plane): IBFV in screen space, per frame (Filters/Core/IBFV/SurfaceIBFV.h, after van Wijk's
// IBFVS). When the view changes, a direction pass draws the mesh once into a framebuffer object,
// over the box around it; its vertex shader projects the static eigenvectors (nothing is
// computed on the CPU or uploaded per view) and each pixel gets the step field of its projected
// line tensor and where its surface point was in the previous view. Every frame, a full-screen
// pass over the box advects the two images there (the first one after a change of view fetching
// from the previous pixel) and draws their picture; the mapper then draws the mesh with its
// ordinary shading times the picture at each fragment's pixel. A still view draws the mesh once
// per frame. The CPU twin is tfd::IBFVSurfaceSimulation, fed by the two functions below.
#ifndef tfdIBFVSurfacePass_h
#define tfdIBFVSurfacePass_h

#include "tfdRenderingIBFVModule.h" // for export macro

#include "SurfaceIBFV.h" // for tfd::IBFVSurface, tfd::IBFVView

#include "vtkSmartPointer.h" // for the framebuffer's

#include <initializer_list> // for the framebuffer's textures
#include <memory>           // for std::unique_ptr
#include <string>           // for std::string

class vtkActor;
class vtkDataArray;
class vtkOpenGLFramebufferObject;
class vtkOpenGLRenderWindow;
class vtkPolyData;
class vtkRenderer;
class vtkShaderProgram;
class vtkTextureObject;
class vtkWindow;

/// A framebuffer object of window drawing into textures (attachment k into the k-th) and, where
/// given, into depth; null if incomplete. The planar mapper's targets and the surface pass's.
vtkSmartPointer<vtkOpenGLFramebufferObject> tfdIBFVFramebuffer(vtkOpenGLRenderWindow* window,
  std::initializer_list<vtkTextureObject*> textures, vtkTextureObject* depth = nullptr);

/// The surface IBFV advects, from a surface vtkPolyData and its point tensors (9 or 6
/// components): points, triangles and per point the unit tangent eigenvector of the chosen
/// family (zero at a degenerate point). "" or why not (what tfdSurfaceFieldIO reports: not
/// triangles, non-manifold, tensors of the wrong size or not finite).
TFDRENDERINGIBFV_EXPORT std::string tfdIBFVSurfaceOf(
  vtkPolyData* input, vtkDataArray* tensors, bool minorField, tfd::IBFVSurface& surface);

/// The view in which ren shows act: its model coordinates to clip coordinates, over the
/// renderer's viewport.
TFDRENDERINGIBFV_EXPORT tfd::IBFVView tfdIBFVViewOf(vtkRenderer* ren, vtkActor* act);

class TFDRENDERINGIBFV_EXPORT tfdIBFVSurfacePass
{
public:
  tfdIBFVSurfacePass();
  ~tfdIBFVSurfacePass();
  tfdIBFVSurfacePass(const tfdIBFVSurfacePass&) = delete;
  void operator=(const tfdIBFVSurfacePass&) = delete;

  /// Builds what changed (the surface, the viewport's textures, the directions of a new view)
  /// and runs the frames: the warm-up after a build, then one frame when animating or when the
  /// view changed. onCPU: the CPU path (tfd::IBFVSurfaceSimulation) runs the same frames and
  /// its picture is uploaded for the mapper to draw (no floating point render targets needed).
  /// False with why in error if nothing can be drawn.
  bool Prepare(vtkRenderer* ren, vtkActor* act, vtkPolyData* input, vtkDataArray* tensors,
    const tfd::IBFVParameters& parameters, bool animate, bool onCPU, std::string& error);

  /// The mapper's fragment shader: its colour times the picture at the fragment's pixel.
  static void ReplaceShaderValues(std::string& fragmentShader);
  /// Binds the picture for the mapper's draw, and releases it after.
  void SetShaderParameters(vtkShaderProgram* program);
  void Finish();

  void Release(vtkWindow* window);
  /// Frames run since the warm-up (-1 before the first).
  long long Frame() const;

private:
  bool StepOnCPU(vtkRenderer* ren, vtkActor* act, const tfd::IBFVParameters& parameters,
    bool animate, bool built, std::string& error);
  struct Internals;
  std::unique_ptr<Internals> GL;
};

#endif
