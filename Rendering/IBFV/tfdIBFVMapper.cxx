#include "tfdIBFVMapper.h"

#include "tfdIBFVParameters.h"
#include "tfdIBFVSurfacePass.h"
#include "tfdSurfaceFieldIO.h"
#include "tfdTensorFieldInput.h"

#include "Error.h"
#include "IBFV.h"

#include "tfdIBFVAdvectFS.h"
#include "tfdIBFVProxyFS.h"
#include "tfdIBFVProxyVS.h"
#include "tfdIBFVSurfaceFragmentDec.h"
#include "tfdIBFVSurfaceFragmentImpl.h"
#include "tfdIBFVSurfaceVertexDec.h"
#include "tfdIBFVSurfaceVertexImpl.h"

#include "vtkActor.h"
#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkObjectFactory.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkOpenGLActor.h"
#include "vtkOpenGLCamera.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLHelper.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkOpenGLVertexBufferObject.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtkUnsignedCharArray.h"
#include "vtk_glew.h"

#include <algorithm>
#include <array>

vtkStandardNewMacro(tfdIBFVMapper);

struct tfdIBFVMapper::Internals
{
  // The advection: images[k] holds I_x and I_y (red and green, floats); a step reads images[k]
  // and draws through targets[1 - k] into the other one and into picture, the 8-bit picture both
  // drawing paths look up.
  vtkSmartPointer<vtkTextureObject> directions, noise, images[2], picture;
  vtkSmartPointer<vtkOpenGLFramebufferObject> targets[2];
  std::unique_ptr<vtkOpenGLQuadHelper> advect;
  // The domain's proxy: a rectangle over the bounds, the surface's colours baked into colours.
  // proxy[1] looks them up, proxy[0] draws white over the whole rectangle (a separate program:
  // llvmpipe runs both sides of a branch, so a uniform switch would cost the lookup anyway).
  std::unique_ptr<vtkOpenGLQuadHelper> proxy[2];
  vtkSmartPointer<vtkTextureObject> colours;
  vtkUnsignedCharArray* colouredBy = nullptr; // the point colours baked (nullptr: white)
  vtkMTimeType colouredAt = 0;
  bool plain = false; // no colours to bake: white on the whole rectangle
  vtkNew<vtkMatrix4x4> toClip;
  bool drewProxy = false;
  int current = 0;
  bool ready = false;
  long long steps = 0;
  long long frame = -1;
  std::array<double, 4> bounds{};
  // The simulation's textures reach margin texels beyond the bounds on each side: size[0] x
  // size[1] texels in all.
  int margin = 0;
  int size[2] = { 0, 0 };

  // What the textures were built from, and in which window.
  tfd::IBFVSource source;
  vtkOpenGLRenderWindow* window = nullptr;
  std::unique_ptr<tfd::TensorFieldInput> field;
  std::vector<std::uint8_t> inside;
  // A surface input (not planar) is drawn by this pass instead (IBFV in screen space).
  std::unique_ptr<tfdIBFVSurfacePass> surface;

  // What a new field replaces: its step texture and baked colours (the images stay).
  void ReleaseField(vtkWindow* w)
  {
    for (auto* t : { &this->directions, &this->colours })
    {
      if (*t)
      {
        (*t)->ReleaseGraphicsResources(w);
        *t = nullptr;
      }
    }
    this->colouredBy = nullptr;
    this->plain = false;
    this->field.reset();
    this->inside.clear();
  }

  void Release(vtkWindow* w)
  {
    for (auto* t : { &this->directions, &this->noise, &this->images[0], &this->images[1],
           &this->picture, &this->colours })
    {
      if (*t)
      {
        (*t)->ReleaseGraphicsResources(w);
        *t = nullptr;
      }
    }
    for (auto& f : this->targets)
    {
      if (f)
      {
        f->ReleaseGraphicsResources(w);
        f = nullptr;
      }
    }
    for (auto* q : { &this->advect, &this->proxy[0], &this->proxy[1] })
    {
      if (*q)
      {
        (*q)->ReleaseGraphicsResources(w);
        q->reset();
      }
    }
    this->colouredBy = nullptr;
    this->plain = false;
    this->field.reset();
    this->inside.clear();
    this->ready = false;
    this->window = nullptr;
  }
};

namespace
{
vtkSmartPointer<vtkTextureObject> FloatTexture(vtkOpenGLRenderWindow* window, int w, int h,
  int components, const float* data, bool linear)
{
  static const unsigned int internal[] = { GL_R32F, GL_RG32F, GL_RGB32F, GL_RGBA32F };
  static const unsigned int format[] = { GL_RED, GL_RG, GL_RGB, GL_RGBA };
  auto t = vtkSmartPointer<vtkTextureObject>::New();
  t->SetContext(window);
  t->SetInternalFormat(internal[components - 1]);
  t->SetFormat(format[components - 1]);
  t->SetDataType(GL_FLOAT);
  t->SetWrapS(vtkTextureObject::ClampToEdge);
  t->SetWrapT(vtkTextureObject::ClampToEdge);
  t->SetMinificationFilter(linear ? vtkTextureObject::Linear : vtkTextureObject::Nearest);
  t->SetMagnificationFilter(linear ? vtkTextureObject::Linear : vtkTextureObject::Nearest);
  if (!t->Create2DFromRaw(static_cast<unsigned int>(w), static_cast<unsigned int>(h), components,
        VTK_FLOAT, const_cast<float*>(data)))
  {
    return nullptr;
  }
  return t;
}

// The step field (tfd::IBFVStepField) as the directions texture's texels: d V_x in texture
// coordinates, the sign of V_y and the weight of I_x.
std::vector<float> StepTexels(const tfd::IBFVSetUp& setUp, int w, int h)
{
  const std::size_t n = static_cast<std::size_t>(w) * h;
  std::vector<float> texels(4 * n);
  for (std::size_t k = 0; k < n; ++k)
  {
    const tfd::IBFVStepField& step = setUp.steps[k];
    texels[4 * k] = step.dx / static_cast<float>(w);
    texels[4 * k + 1] = step.dy / static_cast<float>(h);
    texels[4 * k + 2] = step.signY;
    texels[4 * k + 3] = step.weightX;
  }
  return texels;
}

// The noise patterns (count slices of resolution^2 texels, as MakeIBFVNoise lays them out) as
// a 3D texture, tiled over the picture in x and y.
vtkSmartPointer<vtkTextureObject> NoiseTexture(
  vtkOpenGLRenderWindow* window, int resolution, int count, const float* data)
{
  auto t = vtkSmartPointer<vtkTextureObject>::New();
  t->SetContext(window);
  t->SetInternalFormat(GL_R32F);
  t->SetFormat(GL_RED);
  t->SetDataType(GL_FLOAT);
  t->SetWrapS(vtkTextureObject::Repeat);
  t->SetWrapT(vtkTextureObject::Repeat);
  t->SetWrapR(vtkTextureObject::ClampToEdge);
  t->SetMinificationFilter(vtkTextureObject::Nearest);
  t->SetMagnificationFilter(vtkTextureObject::Nearest);
  if (!t->Create3DFromRaw(static_cast<unsigned int>(resolution),
        static_cast<unsigned int>(resolution), static_cast<unsigned int>(count), 1, VTK_FLOAT,
        const_cast<float*>(data)))
  {
    return nullptr;
  }
  return t;
}

// The 8-bit picture (one channel), sampled linearly when drawn.
vtkSmartPointer<vtkTextureObject> PictureTexture(
  vtkOpenGLRenderWindow* window, int w, int h, const unsigned char* data)
{
  auto t = vtkSmartPointer<vtkTextureObject>::New();
  t->SetContext(window);
  t->SetInternalFormat(GL_R8);
  t->SetFormat(GL_RED);
  t->SetDataType(GL_UNSIGNED_BYTE);
  t->SetWrapS(vtkTextureObject::ClampToEdge);
  t->SetWrapT(vtkTextureObject::ClampToEdge);
  t->SetMinificationFilter(vtkTextureObject::Linear);
  t->SetMagnificationFilter(vtkTextureObject::Linear);
  if (!t->Create2DFromRaw(static_cast<unsigned int>(w), static_cast<unsigned int>(h), 1,
        VTK_UNSIGNED_CHAR, const_cast<unsigned char*>(data)))
  {
    return nullptr;
  }
  return t;
}

} // namespace

tfdIBFVMapper::tfdIBFVMapper()
  : GL(new Internals)
{
  tfd::InitializeIBFVHolder(*this);
  // The texture coordinates come from the vertices' own coordinates.
  this->SetVBOShiftScaleMethod(vtkOpenGLVertexBufferObject::DISABLE_SHIFT_SCALE);
}

tfdIBFVMapper::~tfdIBFVMapper() = default;

long long tfdIBFVMapper::GetFrame() const
{
  if (this->GL->surface)
  {
    return this->GL->surface->Frame();
  }
  return this->GL->frame;
}

bool tfdIBFVMapper::IsSupported(vtkRenderWindow* window)
{
  auto* gl = vtkOpenGLRenderWindow::SafeDownCast(window);
  if (!gl)
  {
    return false;
  }
  gl->MakeCurrent();
  int major = 0, minor = 0;
  gl->GetOpenGLVersion(major, minor);
  if (major < 3)
  {
    return false; // not rendered yet, or a context older than the 3.2 VTK needs
  }
  const float texels[4] = {};
  vtkSmartPointer<vtkTextureObject> t = FloatTexture(gl, 2, 2, 1, texels, true);
  if (!t)
  {
    return false;
  }
  vtkSmartPointer<vtkOpenGLFramebufferObject> f = tfdIBFVFramebuffer(gl, { t });
  if (f)
  {
    f->ReleaseGraphicsResources(gl);
  }
  t->ReleaseGraphicsResources(gl);
  return f != nullptr;
}

bool tfdIBFVMapper::PrepareTextures(vtkRenderer* ren)
{
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  Internals& gl = *this->GL;
  if (!window)
  {
    vtkErrorMacro(<< "the IBFV mapper needs an OpenGL render window");
    return false;
  }
  const tfd::IBFVParameters p = tfd::IBFVParametersOf(*this);
  std::string why = tfd::CheckIBFVParameters(p);
  if (why.empty())
  {
    why = tfd::CheckIBFVSize(this->Size);
  }
  vtkPolyData* input = this->GetInput();
  vtkDataArray* tensors = input ? this->GetInputArrayToProcess(0, input) : nullptr;
  const bool same =
    gl.ready && gl.window == window && gl.source.Same(input, tensors, p, this->Size);
  const int margin = tfd::IBFVMargin(p, this->Size[0], this->Size[1]);
  const int w = this->Size[0] + 2 * margin, h = this->Size[1] + 2 * margin;
  // A new field with the same parameters and size, animated: the images keep what they have
  // accumulated and only the step field changes, so the animation goes on across field updates
  // (an app that shows a new field at every mouse move) instead of restarting from the noise.
  // A still texture is rebuilt from the noise, so that it is the same whatever came before.
  const bool keep = !same && this->Animate && gl.ready && gl.window == window &&
    gl.source.parameters == p && gl.source.size[0] == this->Size[0] &&
    gl.source.size[1] == this->Size[1];
  if (!same)
  {
    if (keep)
    {
      gl.ReleaseField(window);
    }
    else
    {
      gl.Release(window);
    }
    // Kept for baking the proxy's colours (its mesh refers to the domain's storage: no copies).
    gl.field.reset(new tfd::TensorFieldInput);
    tfd::TensorFieldInput& field = *gl.field;
    if (why.empty())
    {
      why = tfd::ReadTensorFieldInput(input, tensors, field);
    }
    if (!why.empty())
    {
      vtkErrorMacro(<< why);
      return false;
    }
    double b[6];
    input->GetBounds(b);
    gl.bounds = { b[0], b[1], b[2], b[3] };
    // The field and the advection's set-up come from the core, as for the CPU simulation.
    tfd::IBFVDirections d;
    tfd::IBFVSetUp setUp;
    try
    {
      d = tfd::SampleIBFVDirections(field.mesh, field.u.data(), field.v.data(), gl.bounds,
        this->Size[0], this->Size[1], p.minorField, margin);
      setUp = tfd::MakeIBFVSetUp(p, d);
    }
    catch (const tfd::Error& e)
    {
      vtkErrorMacro(<< e.what());
      return false;
    }
    // The set-up as textures: per texel the step field (tfd::IBFVStepField) with d V_x in
    // texture coordinates, and both images' start with its picture. Clamping the sources to the
    // texel centres, as the CPU simulation does, is what the textures' clamp-to-edge bilinear
    // lookups do by themselves.
    if (keep)
    {
      const std::vector<float> texels = StepTexels(setUp, w, h);
      window->MakeCurrent();
      gl.directions = FloatTexture(window, w, h, 4, texels.data(), false);
      if (!gl.directions)
      {
        vtkErrorMacro(<< "the IBFV mapper could not upload the new field's step texture");
        gl.Release(window);
        return false;
      }
      gl.inside = tfd::IBFVPictureOf(d, d.inside);
      gl.source.Remember(input, tensors, p, this->Size);
    }
    else
    {
      const std::size_t n = static_cast<std::size_t>(w) * h;
      const std::vector<float> texels = StepTexels(setUp, w, h);
      std::vector<float> start(2 * n);
      std::vector<unsigned char> picture(n);
      const float contrast = static_cast<float>(p.contrast);
      const float brightness = static_cast<float>(p.brightness);
      for (std::size_t k = 0; k < n; ++k)
      {
        start[2 * k] = start[2 * k + 1] = setUp.start[k];
        picture[k] = tfd::IBFVGrey8(tfd::IBFVStretch(setUp.start[k], contrast, brightness));
      }
      const std::vector<float>& noise = setUp.noise;
      window->MakeCurrent();
      gl.directions = FloatTexture(window, w, h, 4, texels.data(), false);
      gl.noise = NoiseTexture(window, p.noiseResolution, p.numberOfPatterns, noise.data());
      gl.picture = PictureTexture(window, w, h, picture.data());
      bool made = gl.directions && gl.noise && gl.picture;
      for (int k = 0; k < 2 && made; ++k)
      {
        gl.images[k] = FloatTexture(window, w, h, 2, start.data(), true);
        made = gl.images[k] != nullptr;
      }
      for (int k = 0; k < 2 && made; ++k)
      {
        gl.targets[k] = tfdIBFVFramebuffer(window, { gl.images[k], gl.picture });
        made = gl.targets[k] != nullptr;
      }
      gl.advect.reset(new vtkOpenGLQuadHelper(window, nullptr, tfdIBFVAdvectFS, ""));
      if (!made || !gl.advect->Program)
      {
        vtkErrorMacro(<< "this OpenGL context cannot render into floating point textures; the IBFV "
                         "mapper cannot draw (use tfdIBFVImage instead)");
        gl.Release(window);
        return false;
      }
      gl.window = window;
      gl.inside = tfd::IBFVPictureOf(d, d.inside);
      gl.margin = margin;
      gl.size[0] = w;
      gl.size[1] = h;
      gl.source.Remember(input, tensors, p, this->Size);
      gl.current = 0;
      gl.steps = 0;
      gl.frame = -static_cast<long long>(p.warmUpFrames);
      gl.ready = true;
    }
  }
  if (!same || this->Animate)
  {
    // The warm-up on the first render, then one frame per render.
    const long long frames = same || keep ? 1 : p.warmUpFrames;
    vtkOpenGLState* state = window->GetState();
    vtkOpenGLState::ScopedglViewport viewport(state);
    vtkOpenGLState::ScopedglEnableDisable blend(state, GL_BLEND);
    vtkOpenGLState::ScopedglEnableDisable depth(state, GL_DEPTH_TEST);
    vtkOpenGLState::ScopedglEnableDisable scissor(state, GL_SCISSOR_TEST);
    state->vtkglDisable(GL_BLEND);
    state->vtkglDisable(GL_DEPTH_TEST);
    state->vtkglDisable(GL_SCISSOR_TEST);
    state->PushFramebufferBindings();
    window->GetShaderCache()->ReadyShaderProgram(gl.advect->Program);
    vtkShaderProgram* program = gl.advect->Program;
    gl.directions->Activate();
    gl.noise->Activate();
    program->SetUniformi("directions", gl.directions->GetTextureUnit());
    program->SetUniformi("noise", gl.noise->GetTextureUnit());
    program->SetUniformf("blendAlpha", static_cast<float>(p.blendAlpha));
    const float span = static_cast<float>(p.noiseCellSize * p.noiseResolution);
    const float noiseScale[2] = { w / span, h / span };
    program->SetUniform2f("noiseScale", noiseScale);
    program->SetUniformf("contrast", static_cast<float>(p.contrast));
    program->SetUniformf("brightness", static_cast<float>(p.brightness));
    for (long long f = 0; f < frames; ++f)
    {
      for (int s = 0; s < p.stepsPerFrame; ++s)
      {
        const int next = 1 - gl.current;
        gl.targets[next]->Bind();
        // Straight to GL: the state cache keeps one set of draw buffers for whichever
        // framebuffer is bound and skips the call when the other target last had the same.
        const GLenum drawBuffers[2] = { GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1 };
        glDrawBuffers(2, drawBuffers);
        state->vtkglViewport(0, 0, w, h);
        gl.images[gl.current]->Activate();
        program->SetUniformi("images", gl.images[gl.current]->GetTextureUnit());
        const int k = tfd::IBFVPatternOfStep(++gl.steps, p.numberOfPatterns);
        program->SetUniformf("pattern", (k + 0.5f) / p.numberOfPatterns);
        gl.advect->Render();
        gl.images[gl.current]->Deactivate();
        gl.current = next;
      }
      ++gl.frame;
    }
    gl.directions->Deactivate();
    gl.noise->Deactivate();
    state->PopFramebufferBindings();
  }
  return true;
}

void tfdIBFVMapper::RenderPiece(vtkRenderer* ren, vtkActor* act)
{
  // The input must be up to date before the textures are built from it.
  if (!this->Static && this->GetInputAlgorithm())
  {
    this->GetInputAlgorithm()->Update();
  }
  if (this->GetInput() && tfd::IsSurface(this->GetInput()))
  {
    this->RenderSurface(ren, act);
    return;
  }
  this->GL->surface.reset();
  if (!this->GetInput() || !this->PrepareTextures(ren))
  {
    return;
  }
  this->GL->drewProxy = this->DrawProxy(ren, act);
  if (!this->GL->drewProxy)
  {
    this->Superclass::RenderPiece(ren, act);
  }
}

void tfdIBFVMapper::RenderSurface(vtkRenderer* ren, vtkActor* act)
{
  Internals& gl = *this->GL;
  if (gl.ready)
  {
    gl.Release(ren->GetRenderWindow()); // from planar to surface input
  }
  if (!gl.surface)
  {
    gl.surface.reset(new tfdIBFVSurfacePass);
  }
  std::string why = tfd::CheckIBFVSize(this->Size);
  vtkPolyData* input = this->GetInput();
  if (why.empty() &&
    !gl.surface->Prepare(ren, act, input, this->GetInputArrayToProcess(0, input),
      tfd::IBFVParametersOf(*this), this->Animate, this->ComputeOnCPU, why))
  {
    vtkErrorMacro(<< why);
    return;
  }
  gl.drewProxy = false;
  this->Superclass::RenderPiece(ren, act);
}

bool tfdIBFVMapper::GetDrewProxy() const
{
  return this->GL->drewProxy;
}

vtkUnsignedCharArray* tfdIBFVMapper::ProxyColours(vtkActor* act, bool& possible)
{
  // The proxy draws what the surface would show unlit and opaque, coloured by the actor or by
  // point colours; anything else (lighting, translucency, wireframe, cell colours, colours
  // interpolated through a texture map, picking) takes the surface's own triangles.
  vtkProperty* property = act->GetProperty();
  possible = !property->GetLighting() && property->GetRepresentation() == VTK_SURFACE &&
    !property->GetEdgeVisibility() && !act->HasTranslucentPolygonalGeometry() &&
    !act->GetTexture();
  if (!possible)
  {
    return nullptr;
  }
  int cellFlag = 0;
  vtkUnsignedCharArray* colours = this->MapScalars(this->GetInput(), 1.0, cellFlag);
  if (this->ColorCoordinates || (colours && (cellFlag != 0 ||
        colours->GetNumberOfTuples() != this->GetInput()->GetNumberOfPoints() ||
        colours->GetNumberOfComponents() != 4)))
  {
    possible = false;
    return nullptr;
  }
  return colours;
}

bool tfdIBFVMapper::BakeColours(vtkUnsignedCharArray* colours)
{
  Internals& gl = *this->GL;
  const vtkMTimeType at = colours ? colours->GetMTime() : 0;
  if ((gl.colours || gl.plain) && gl.colouredBy == colours && gl.colouredAt == at)
  {
    return true;
  }
  if (gl.colours)
  {
    gl.colours->ReleaseGraphicsResources(gl.window);
    gl.colours = nullptr;
  }
  gl.colouredBy = colours;
  gl.colouredAt = at;
  gl.plain = !colours && std::all_of(gl.inside.begin(), gl.inside.end(), [](std::uint8_t in) {
    return in != 0;
  });
  if (gl.plain)
  {
    return true; // white everywhere: nothing to bake
  }
  // Each texel gets the point colours interpolated linearly at its centre, as the surface's
  // triangles would (alpha: on the domain or not).
  const int w = this->Size[0], h = this->Size[1];
  std::vector<unsigned char> texels(4 * static_cast<std::size_t>(w) * h, 255);
  std::vector<std::uint8_t> rgb;
  if (colours)
  {
    std::vector<double> channels[3];
    for (int c = 0; c < 3; ++c)
    {
      channels[c].resize(colours->GetNumberOfTuples());
      for (vtkIdType k = 0; k < colours->GetNumberOfTuples(); ++k)
      {
        channels[c][k] = colours->GetValue(4 * k + c);
      }
    }
    rgb = tfd::SampleIBFVColours(gl.field->mesh, channels[0].data(), channels[1].data(),
      channels[2].data(), gl.bounds, w, h);
  }
  for (std::size_t k = 0; k < gl.inside.size(); ++k)
  {
    texels[4 * k + 3] = gl.inside[k] ? 255 : 0;
    for (int c = 0; colours && gl.inside[k] && c < 3; ++c)
    {
      texels[4 * k + c] = rgb[3 * k + c];
    }
  }
  gl.colours = vtkSmartPointer<vtkTextureObject>::New();
  gl.colours->SetContext(gl.window);
  gl.colours->SetWrapS(vtkTextureObject::ClampToEdge);
  gl.colours->SetWrapT(vtkTextureObject::ClampToEdge);
  gl.colours->SetMinificationFilter(vtkTextureObject::Linear);
  gl.colours->SetMagnificationFilter(vtkTextureObject::Linear);
  if (!gl.colours->Create2DFromRaw(static_cast<unsigned int>(w), static_cast<unsigned int>(h), 4,
        VTK_UNSIGNED_CHAR, texels.data()))
  {
    gl.colours = nullptr;
    gl.colouredBy = nullptr;
    return false;
  }
  return true;
}

bool tfdIBFVMapper::DrawProxy(vtkRenderer* ren, vtkActor* act)
{
  Internals& gl = *this->GL;
  bool possible = false;
  vtkUnsignedCharArray* colours = this->ProxyColours(act, possible);
  if (!possible || ren->GetSelector() || !this->BakeColours(colours))
  {
    return false;
  }
  const bool baked = gl.colours != nullptr;
  std::unique_ptr<vtkOpenGLQuadHelper>& proxy = gl.proxy[baked ? 1 : 0];
  if (!proxy)
  {
    std::string fs = tfdIBFVProxyFS;
    if (baked)
    {
      vtkShaderProgram::Substitute(fs, "//VTK::System::Dec", "//VTK::System::Dec\n#define BAKED");
    }
    proxy.reset(new vtkOpenGLQuadHelper(gl.window, tfdIBFVProxyVS, fs.c_str(), ""));
  }
  if (!proxy->Program)
  {
    return false;
  }
  // Model to clip coordinates, as the polygonal mapper composes them (VTK keeps them transposed).
  vtkMatrix4x4 *wcvc = nullptr, *vcdc = nullptr, *wcdc = nullptr;
  vtkMatrix3x3* normals = nullptr;
  static_cast<vtkOpenGLCamera*>(ren->GetActiveCamera())
    ->GetKeyMatrices(ren, wcvc, normals, vcdc, wcdc);
  if (act->GetIsIdentity())
  {
    gl.toClip->DeepCopy(wcdc);
  }
  else
  {
    vtkMatrix4x4* mcwc = nullptr;
    vtkMatrix3x3* actorNormals = nullptr;
    static_cast<vtkOpenGLActor*>(act)->GetKeyMatrices(mcwc, actorNormals);
    vtkMatrix4x4::Multiply4x4(mcwc, wcdc, gl.toClip);
  }
  // The unlit colour VTK gives a surface: ambient plus diffuse, each the property's colour or
  // the point colour.
  vtkProperty* property = act->GetProperty();
  float factor[3];
  for (int c = 0; c < 3; ++c)
  {
    factor[c] = static_cast<float>(colours
        ? property->GetAmbient() + property->GetDiffuse()
        : property->GetAmbient() * property->GetAmbientColor()[c] +
          property->GetDiffuse() * property->GetDiffuseColor()[c]);
  }
  double b[6];
  this->GetInput()->GetBounds(b);
  const float bounds[4] = { static_cast<float>(gl.bounds[0]), static_cast<float>(gl.bounds[2]),
    static_cast<float>(gl.bounds[1]), static_cast<float>(gl.bounds[3]) };
  gl.window->GetShaderCache()->ReadyShaderProgram(proxy->Program);
  vtkShaderProgram* program = proxy->Program;
  gl.picture->Activate();
  program->SetUniformi("picture", gl.picture->GetTextureUnit());
  if (baked)
  {
    gl.colours->Activate();
    program->SetUniformi("colours", gl.colours->GetTextureUnit());
  }
  // The picture texture reaches the margin beyond the bounds: the bounds' part of it.
  const float window[4] = { static_cast<float>(gl.margin) / gl.size[0],
    static_cast<float>(gl.margin) / gl.size[1], static_cast<float>(this->Size[0]) / gl.size[0],
    static_cast<float>(this->Size[1]) / gl.size[1] };
  program->SetUniform4f("pictureWindow", window);
  program->SetUniformMatrix("MCDCMatrix", gl.toClip);
  program->SetUniform4f("bounds", bounds);
  program->SetUniformf("planeZ", static_cast<float>(0.5 * (b[4] + b[5])));
  program->SetUniform3f("colourFactor", factor);
  proxy->Render();
  if (baked)
  {
    gl.colours->Deactivate();
  }
  gl.picture->Deactivate();
  return true;
}

void tfdIBFVMapper::ReplaceShaderValues(
  std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren, vtkActor* act)
{
  // Each tag is kept at the head of its replacement for the superclass to fill in.
  std::string vs = shaders[vtkShader::Vertex]->GetSource();
  std::string fs = shaders[vtkShader::Fragment]->GetSource();
  if (this->GL->surface)
  {
    tfdIBFVSurfacePass::ReplaceShaderValues(fs);
    shaders[vtkShader::Fragment]->SetSource(fs);
    this->Superclass::ReplaceShaderValues(shaders, ren, act);
    return;
  }
  vtkShaderProgram::Substitute(vs, "//VTK::PositionVC::Dec", tfdIBFVSurfaceVertexDec);
  vtkShaderProgram::Substitute(vs, "//VTK::PositionVC::Impl", tfdIBFVSurfaceVertexImpl);
  vtkShaderProgram::Substitute(fs, "//VTK::Light::Dec", tfdIBFVSurfaceFragmentDec);
  vtkShaderProgram::Substitute(fs, "//VTK::Light::Impl", tfdIBFVSurfaceFragmentImpl);
  shaders[vtkShader::Vertex]->SetSource(vs);
  shaders[vtkShader::Fragment]->SetSource(fs);
  this->Superclass::ReplaceShaderValues(shaders, ren, act);
}

void tfdIBFVMapper::SetMapperShaderParameters(
  vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* act)
{
  this->Superclass::SetMapperShaderParameters(cellBO, ren, act);
  Internals& gl = *this->GL;
  vtkShaderProgram* program = cellBO.Program;
  if (gl.surface)
  {
    gl.surface->SetShaderParameters(program);
    return;
  }
  if (!gl.ready || !program)
  {
    return;
  }
  gl.picture->Activate();
  program->SetUniformi("ibfvPicture", gl.picture->GetTextureUnit());
  // The picture texture covers the bounds and the margin around them.
  const double tx = (gl.bounds[1] - gl.bounds[0]) / this->Size[0];
  const double ty = (gl.bounds[3] - gl.bounds[2]) / this->Size[1];
  const float origin[2] = { static_cast<float>(gl.bounds[0] - gl.margin * tx),
    static_cast<float>(gl.bounds[2] - gl.margin * ty) };
  const float extent[2] = { static_cast<float>(gl.size[0] * tx),
    static_cast<float>(gl.size[1] * ty) };
  program->SetUniform2f("ibfvOrigin", origin);
  program->SetUniform2f("ibfvExtent", extent);
}

void tfdIBFVMapper::RenderPieceFinish(vtkRenderer* ren, vtkActor* act)
{
  Internals& gl = *this->GL;
  if (gl.ready)
  {
    gl.picture->Deactivate();
  }
  if (gl.surface)
  {
    gl.surface->Finish();
  }
  this->Superclass::RenderPieceFinish(ren, act);
}

void tfdIBFVMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  this->GL->Release(window);
  this->GL->frame = -1;
  if (this->GL->surface)
  {
    this->GL->surface->Release(window);
  }
  this->Superclass::ReleaseGraphicsResources(window);
}

void tfdIBFVMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  tfd::PrintIBFVParameters(*this, os, indent);
  os << indent << "Animate: " << this->Animate << "\n";
  os << indent << "ComputeOnCPU: " << this->ComputeOnCPU << "\n";
  os << indent << "Frame: " << this->GL->frame << "\n";
  os << indent << "DrewProxy: " << this->GL->drewProxy << "\n";
}
