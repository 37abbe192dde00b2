#include "tfdIBFVSurfacePass.h"

#include "tfdIBFVParameters.h"
#include "tfdSurfaceFieldIO.h"

#include "Error.h"

#include "tfdIBFVSurfaceAdvectFS.h"
#include "tfdIBFVSurfaceDirectionsFS.h"
#include "tfdIBFVSurfaceDirectionsVS.h"
#include "tfdIBFVSurfaceScreenFragmentDec.h"
#include "tfdIBFVSurfaceScreenFragmentImpl.h"
#include "tfdIBFVSurfaceStepVS.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkOpenGLBufferObject.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkOpenGLVertexArrayObject.h"
#include "vtkPolyData.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

std::string tfdIBFVSurfaceOf(
  vtkPolyData* input, vtkDataArray* tensors, bool minorField, tfd::IBFVSurface& surface)
{
  tfd::SurfaceFieldInput in;
  std::string why = tfd::ReadSurfaceFieldInput(input, tensors, in);
  if (!why.empty())
  {
    return why;
  }
  const tfd::SurfaceMesh& mesh = *in.mesh;
  surface.xyz = mesh.Coordinates();
  surface.triangles = mesh.Connectivity();
  surface.directions.assign(surface.xyz.size(), 0.0);
  for (tfd::SurfaceMesh::Id p = 0; p < mesh.NumberOfPoints(); ++p)
  {
    const double u = in.field.u[p], v = in.field.v[p];
    if (u == 0.0 && v == 0.0)
    {
      continue; // degenerate: no direction
    }
    // The major eigenvector at half the deviator's angle, the minor one a right angle on.
    const double theta = 0.5 * std::atan2(v, u) + (minorField ? 0.5 * vtkMath::Pi() : 0.0);
    const tfd::SurfaceMesh::Vector e = mesh.Direction(p, theta);
    std::copy(e.begin(), e.end(), surface.directions.begin() + 3 * p);
  }
  return {};
}

tfd::IBFVView tfdIBFVViewOf(vtkRenderer* ren, vtkActor* act)
{
  tfd::IBFVView view;
  int x = 0, y = 0;
  ren->GetTiledSizeAndOrigin(&view.width, &view.height, &x, &y);
  const double aspect = view.height > 0 ? static_cast<double>(view.width) / view.height : 1.0;
  vtkNew<vtkMatrix4x4> toClip;
  toClip->DeepCopy(ren->GetActiveCamera()->GetCompositeProjectionTransformMatrix(aspect, -1, 1));
  if (act && !act->GetIsIdentity())
  {
    vtkMatrix4x4::Multiply4x4(toClip, act->GetMatrix(), toClip);
  }
  for (int r = 0; r < 4; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      view.worldToClip[4 * r + c] = toClip->GetElement(r, c);
    }
  }
  return view;
}

namespace
{
// A 2D texture of w x h texels (data may be null), clamped to the edge.
vtkSmartPointer<vtkTextureObject> Texture2D(vtkOpenGLRenderWindow* window, int w, int h,
  unsigned int internalFormat, unsigned int format, int components, int vtkType, void* data,
  bool linear)
{
  auto t = vtkSmartPointer<vtkTextureObject>::New();
  t->SetContext(window);
  t->SetInternalFormat(internalFormat);
  t->SetFormat(format);
  t->SetDataType(vtkType == VTK_FLOAT ? GL_FLOAT : GL_UNSIGNED_BYTE);
  t->SetWrapS(vtkTextureObject::ClampToEdge);
  t->SetWrapT(vtkTextureObject::ClampToEdge);
  t->SetMinificationFilter(linear ? vtkTextureObject::Linear : vtkTextureObject::Nearest);
  t->SetMagnificationFilter(linear ? vtkTextureObject::Linear : vtkTextureObject::Nearest);
  if (!t->Create2DFromRaw(static_cast<unsigned int>(w), static_cast<unsigned int>(h), components,
        vtkType, data))
  {
    return nullptr;
  }
  return t;
}

} // namespace

vtkSmartPointer<vtkOpenGLFramebufferObject> tfdIBFVFramebuffer(vtkOpenGLRenderWindow* window,
  std::initializer_list<vtkTextureObject*> textures, vtkTextureObject* depth)
{
  auto f = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
  f->SetContext(window);
  window->GetState()->PushFramebufferBindings();
  f->Bind();
  unsigned int k = 0;
  for (vtkTextureObject* t : textures)
  {
    f->AddColorAttachment(k++, t);
  }
  if (depth)
  {
    f->AddDepthAttachment(depth);
  }
  const bool complete = f->CheckFrameBufferStatus(vtkOpenGLFramebufferObject::GetDrawMode()) != 0;
  window->GetState()->PopFramebufferBindings();
  return complete ? f : nullptr;
}

struct tfdIBFVSurfacePass::Internals
{
  vtkOpenGLRenderWindow* window = nullptr;
  // The surface, its buffers and what it was built from.
  tfd::IBFVSource source;
  tfd::IBFVSurface surface;
  // The CPU path, when the picture is computed there and only drawn with OpenGL.
  std::unique_ptr<tfd::IBFVSurfaceSimulation> cpu;
  std::vector<std::uint8_t> composed;
  // Points and their unit tangent eigenvectors: static, the direction pass projects them.
  vtkNew<vtkOpenGLBufferObject> positions, eigenvectors, indices;
  vtkNew<vtkOpenGLVertexArrayObject> vao;
  vtkShaderProgram* directionsProgram = nullptr;
  std::size_t indexCount = 0;
  vtkSmartPointer<vtkTextureObject> noise;
  // The viewport's: images[k] holds I_x, I_y; directions and motion come from the direction pass.
  int width = 0, height = 0;
  // depth: the direction pass's, shared by all three targets, so that a step reaches only the
  // pixels the surface covers.
  vtkSmartPointer<vtkTextureObject> images[2], picture, directions, motion, depth;
  vtkSmartPointer<vtkOpenGLFramebufferObject> targets[2], directionTarget;
  // The step from the pixel itself, and the one from where the pixel's surface point was.
  std::unique_ptr<vtkOpenGLQuadHelper> advect, advectCarry;
  tfd::IBFVView view;
  std::array<double, 6> bounds{};
  std::array<int, 4> box{}; // the pixels a step advects (tfd::IBFVScreenBox)
  bool haveView = false;
  int current = 0;
  long long steps = 0, frame = -1;
  float viewport[4] = { 0.0f, 0.0f, 1.0f, 1.0f };

  // Where the renderer's viewport lies in the window, for the mapper's lookup of the picture.
  void SetViewport(vtkRenderer* ren)
  {
    int vx = 0, vy = 0, vw = 0, vh = 0;
    ren->GetTiledSizeAndOrigin(&vw, &vh, &vx, &vy);
    this->viewport[0] = static_cast<float>(vx);
    this->viewport[1] = static_cast<float>(vy);
    this->viewport[2] = static_cast<float>(vw);
    this->viewport[3] = static_cast<float>(vh);
  }

  void ReleaseViewport(vtkWindow* w)
  {
    for (auto* t : { &this->images[0], &this->images[1], &this->picture, &this->directions,
           &this->motion, &this->depth })
    {
      if (*t)
      {
        (*t)->ReleaseGraphicsResources(w);
        *t = nullptr;
      }
    }
    for (auto* f : { &this->targets[0], &this->targets[1], &this->directionTarget })
    {
      if (*f)
      {
        (*f)->ReleaseGraphicsResources(w);
        *f = nullptr;
      }
    }
    this->width = this->height = 0;
    this->haveView = false;
  }

  void Release(vtkWindow* w)
  {
    this->ReleaseViewport(w);
    if (this->noise)
    {
      this->noise->ReleaseGraphicsResources(w);
      this->noise = nullptr;
    }
    for (auto* q : { &this->advect, &this->advectCarry })
    {
      if (*q)
      {
        (*q)->ReleaseGraphicsResources(w);
        q->reset();
      }
    }
    this->positions->ReleaseGraphicsResources();
    this->eigenvectors->ReleaseGraphicsResources();
    this->indices->ReleaseGraphicsResources();
    this->vao->ReleaseGraphicsResources();
    this->directionsProgram = nullptr;
    this->cpu.reset();
    this->source = tfd::IBFVSource();
    this->window = nullptr;
  }
};

tfdIBFVSurfacePass::tfdIBFVSurfacePass()
  : GL(new Internals)
{
}

tfdIBFVSurfacePass::~tfdIBFVSurfacePass() = default;

long long tfdIBFVSurfacePass::Frame() const
{
  return this->GL->frame;
}

void tfdIBFVSurfacePass::Release(vtkWindow* window)
{
  this->GL->Release(window);
  this->GL->frame = -1;
}

bool tfdIBFVSurfacePass::Prepare(vtkRenderer* ren, vtkActor* act, vtkPolyData* input,
  vtkDataArray* tensors, const tfd::IBFVParameters& p, bool animate, bool onCPU,
  std::string& error)
{
  Internals& gl = *this->GL;
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  if (!window)
  {
    error = "the IBFV mapper needs an OpenGL render window";
    return false;
  }
  error = tfd::CheckIBFVParameters(p);
  if (!error.empty())
  {
    return false;
  }
  const int noSize[2] = { 0, 0 };
  bool built = false;
  if (gl.window != window || (gl.cpu != nullptr) != onCPU ||
    !gl.source.Same(input, tensors, p, noSize))
  {
    gl.Release(window);
    error = tensors ? tfdIBFVSurfaceOf(input, tensors, p.minorField, gl.surface)
                    : std::string("the input has no point tensors");
    if (!error.empty())
    {
      return false;
    }
    if (onCPU)
    {
      try
      {
        gl.cpu.reset(new tfd::IBFVSurfaceSimulation(p, gl.surface));
      }
      catch (const tfd::Error& e)
      {
        error = e.what();
        return false;
      }
      gl.window = window;
      gl.source.Remember(input, tensors, p, noSize);
      return this->StepOnCPU(ren, act, p, animate, true, error);
    }
    window->MakeCurrent();
    const std::vector<float> xyz(gl.surface.xyz.begin(), gl.surface.xyz.end());
    const std::vector<float> e(gl.surface.directions.begin(), gl.surface.directions.end());
    const std::vector<unsigned int> ids(gl.surface.triangles.begin(), gl.surface.triangles.end());
    gl.indexCount = ids.size();
    // The patterns are 0 or 1: 8 bits hold them exactly, in a quarter of the memory.
    const std::vector<float> patterns =
      tfd::MakeIBFVNoise(p.noiseResolution, p.numberOfPatterns, p.seed);
    std::vector<unsigned char> noise(patterns.size());
    std::transform(patterns.begin(), patterns.end(), noise.begin(),
      [](float v) { return static_cast<unsigned char>(v > 0.5f ? 255 : 0); });
    gl.noise = vtkSmartPointer<vtkTextureObject>::New();
    gl.noise->SetContext(window);
    gl.noise->SetInternalFormat(GL_R8);
    gl.noise->SetFormat(GL_RED);
    gl.noise->SetDataType(GL_UNSIGNED_BYTE);
    gl.noise->SetWrapS(vtkTextureObject::Repeat);
    gl.noise->SetWrapT(vtkTextureObject::Repeat);
    gl.noise->SetWrapR(vtkTextureObject::ClampToEdge);
    gl.noise->SetMinificationFilter(vtkTextureObject::Nearest);
    gl.noise->SetMagnificationFilter(vtkTextureObject::Nearest);
    const bool made = gl.positions->Upload(xyz, vtkOpenGLBufferObject::ArrayBuffer) &&
      gl.eigenvectors->Upload(e, vtkOpenGLBufferObject::ArrayBuffer) &&
      gl.indices->Upload(ids, vtkOpenGLBufferObject::ElementArrayBuffer) &&
      gl.noise->Create3DFromRaw(static_cast<unsigned int>(p.noiseResolution),
        static_cast<unsigned int>(p.noiseResolution), static_cast<unsigned int>(p.numberOfPatterns),
        1, VTK_UNSIGNED_CHAR, noise.data());
    std::string carrying = tfdIBFVSurfaceAdvectFS;
    vtkShaderProgram::Substitute(carrying, "//TFD::Carry::Dec", "#define CARRY");
    gl.advect.reset(
      new vtkOpenGLQuadHelper(window, tfdIBFVSurfaceStepVS, tfdIBFVSurfaceAdvectFS, ""));
    gl.advectCarry.reset(
      new vtkOpenGLQuadHelper(window, tfdIBFVSurfaceStepVS, carrying.c_str(), ""));
    gl.directionsProgram = window->GetShaderCache()->ReadyShaderProgram(
      tfdIBFVSurfaceDirectionsVS, tfdIBFVSurfaceDirectionsFS, "");
    if (!made || !gl.advect->Program || !gl.advectCarry->Program || !gl.directionsProgram)
    {
      error = "this OpenGL context cannot run the surface IBFV passes";
      gl.Release(window);
      return false;
    }
    gl.window = window;
    gl.bounds = tfd::IBFVBounds(gl.surface.xyz);
    gl.source.Remember(input, tensors, p, noSize);
    built = true;
  }

  if (gl.cpu)
  {
    return this->StepOnCPU(ren, act, p, animate, false, error);
  }

  // The viewport's textures; a new size starts the images again from noise.
  const tfd::IBFVView view = tfdIBFVViewOf(ren, act);
  const int w = view.width, h = view.height;
  if (w < 2 || h < 2)
  {
    error = "the renderer's viewport is empty";
    return false;
  }
  vtkOpenGLState* state = window->GetState();
  if (built || w != gl.width || h != gl.height)
  {
    gl.ReleaseViewport(window);
    const std::size_t n = static_cast<std::size_t>(w) * h;
    std::vector<float> start(2 * n);
    std::vector<float> noise = tfd::MakeIBFVNoise(p.noiseResolution, 1, p.seed);
    for (int j = 0; j < h; ++j)
    {
      for (int i = 0; i < w; ++i)
      {
        const std::size_t k = static_cast<std::size_t>(j) * w + i;
        start[2 * k] = start[2 * k + 1] =
          noise[tfd::IBFVNoiseTexel(i, j, p.noiseCellSize, p.noiseResolution)];
      }
    }
    gl.images[0] = Texture2D(window, w, h, GL_RG32F, GL_RG, 2, VTK_FLOAT, start.data(), true);
    gl.images[1] = Texture2D(window, w, h, GL_RG32F, GL_RG, 2, VTK_FLOAT, start.data(), true);
    gl.picture = Texture2D(window, w, h, GL_R8, GL_RED, 1, VTK_UNSIGNED_CHAR, nullptr, true);
    // Half floats are enough for the step (a few pixels, to 1/1000 of a pixel) and cos^2.
    gl.directions = Texture2D(window, w, h, GL_RGBA16F, GL_RGBA, 4, VTK_FLOAT, nullptr, false);
    gl.motion = Texture2D(window, w, h, GL_RG32F, GL_RG, 2, VTK_FLOAT, nullptr, false);
    gl.depth = vtkSmartPointer<vtkTextureObject>::New();
    gl.depth->SetContext(window);
    bool made = gl.images[0] && gl.images[1] && gl.picture && gl.directions && gl.motion &&
      gl.depth->AllocateDepth(
        static_cast<unsigned int>(w), static_cast<unsigned int>(h), vtkTextureObject::Fixed24);
    for (int k = 0; k < 2 && made; ++k)
    {
      gl.targets[k] = tfdIBFVFramebuffer(window, { gl.images[k], gl.picture }, gl.depth);
      made = gl.targets[k] != nullptr;
    }
    gl.directionTarget =
      made ? tfdIBFVFramebuffer(window, { gl.directions, gl.motion }, gl.depth) : nullptr;
    if (!gl.directionTarget)
    {
      error = "this OpenGL context cannot render into floating point textures; the IBFV mapper "
              "cannot draw (use tfd::IBFVSurfaceSimulation instead)";
      gl.ReleaseViewport(window);
      return false;
    }
    gl.width = w;
    gl.height = h;
    gl.current = 0;
    gl.steps = 0;
    gl.frame = -static_cast<long long>(p.warmUpFrames);
    built = true;
  }
  gl.SetViewport(ren);

  vtkOpenGLState::ScopedglViewport viewport(state);
  vtkOpenGLState::ScopedglEnableDisable blend(state, GL_BLEND);
  vtkOpenGLState::ScopedglEnableDisable depth(state, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglEnableDisable scissor(state, GL_SCISSOR_TEST);
  vtkOpenGLState::ScopedglEnableDisable cull(state, GL_CULL_FACE);
  vtkOpenGLState::ScopedglScissor scissorBox(state);
  vtkOpenGLState::ScopedglDepthFunc depthFunc(state);
  vtkOpenGLState::ScopedglDepthMask depthMask(state);
  state->vtkglDisable(GL_BLEND);
  state->vtkglDisable(GL_SCISSOR_TEST);
  state->vtkglDisable(GL_CULL_FACE);
  state->PushFramebufferBindings();
  const GLenum drawBuffers[2] = { GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1 };
  const float size[2] = { static_cast<float>(w), static_cast<float>(h) };

  // A new view: the direction pass, the mesh drawn once into the box around it (the vertex shader
  // projects the static eigenvectors); a still view reuses its directions.
  const bool viewChanged = !gl.haveView || !(view == gl.view);
  const bool carry = viewChanged && gl.haveView;
  if (viewChanged)
  {
    gl.box = tfd::IBFVScreenBox(view, gl.bounds);
    vtkNew<vtkMatrix4x4> now, before;
    for (int r = 0; r < 4; ++r)
    {
      for (int c = 0; c < 4; ++c)
      {
        // Transposed: VTK's SetUniformMatrix hands the rows to GLSL as columns.
        now->SetElement(c, r, view.worldToClip[4 * r + c]);
        before->SetElement(c, r, (gl.haveView ? gl.view : view).worldToClip[4 * r + c]);
      }
    }
    gl.directionTarget->Bind();
    glDrawBuffers(2, drawBuffers);
    state->vtkglViewport(0, 0, w, h);
    // Only the box is cleared and drawn: the steps read the directions there alone.
    state->vtkglEnable(GL_SCISSOR_TEST);
    state->vtkglScissor(gl.box[0], gl.box[1], gl.box[2] - gl.box[0], gl.box[3] - gl.box[1]);
    state->vtkglEnable(GL_DEPTH_TEST);
    state->vtkglDepthFunc(GL_LEQUAL);
    state->vtkglDepthMask(GL_TRUE);
    const float clearDirection[4] = { 0.0f, 0.0f, 1.0f, 0.5f }, clearMotion[4] = { 0, 0, 0, 0 };
    glClearBufferfv(GL_COLOR, 0, clearDirection);
    glClearBufferfv(GL_COLOR, 1, clearMotion);
    state->vtkglClearDepth(1.0);
    state->vtkglClear(GL_DEPTH_BUFFER_BIT);
    vtkShaderProgram* program = gl.directionsProgram;
    window->GetShaderCache()->ReadyShaderProgram(program);
    program->SetUniformMatrix("worldToClip", now);
    program->SetUniformMatrix("previousToClip", before);
    program->SetUniform2f("size", size);
    program->SetUniformf("advectionStep", static_cast<float>(p.advectionStep));
    gl.vao->Bind();
    gl.vao->AddAttributeArray(program, gl.positions, "vertexMC", 0, 3 * sizeof(float), VTK_FLOAT,
      3, false);
    gl.vao->AddAttributeArray(program, gl.eigenvectors, "eigenvector", 0, 3 * sizeof(float),
      VTK_FLOAT, 3, false);
    gl.indices->Bind();
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(gl.indexCount), GL_UNSIGNED_INT, nullptr);
    gl.indices->Release();
    gl.vao->Release();
    gl.view = view;
    gl.haveView = true;
  }

  // The frames: the warm-up after a build, then one per render while animating or turning.
  const long long frames = built ? p.warmUpFrames : ((animate || viewChanged) ? 1 : 0);
  if (frames > 0)
  {
    // Only the pixels the surface covers are advected, those where the direction pass left a
    // depth nearer than the quad's far plane (the CPU path steps the same pixels), and only in
    // the box around it.
    state->vtkglEnable(GL_DEPTH_TEST);
    state->vtkglDepthFunc(GL_GREATER);
    state->vtkglDepthMask(GL_FALSE);
    state->vtkglEnable(GL_SCISSOR_TEST);
    state->vtkglScissor(gl.box[0], gl.box[1], gl.box[2] - gl.box[0], gl.box[3] - gl.box[1]);
    gl.directions->Activate();
    gl.motion->Activate();
    gl.noise->Activate();
    const float span = static_cast<float>(p.noiseCellSize * p.noiseResolution);
    const float noiseScale[2] = { w / span, h / span };
    bool first = true;
    for (long long f = 0; f < frames; ++f)
    {
      for (int s = 0; s < p.stepsPerFrame; ++s)
      {
        vtkOpenGLQuadHelper& step = carry && first ? *gl.advectCarry : *gl.advect;
        first = false;
        vtkShaderProgram* program = step.Program;
        window->GetShaderCache()->ReadyShaderProgram(program);
        program->SetUniformi("directions", gl.directions->GetTextureUnit());
        if (program->IsUniformUsed("motion"))
        {
          program->SetUniformi("motion", gl.motion->GetTextureUnit());
        }
        program->SetUniformi("noise", gl.noise->GetTextureUnit());
        program->SetUniformf("blendAlpha", static_cast<float>(p.blendAlpha));
        program->SetUniform2f("noiseScale", noiseScale);
        program->SetUniformf("contrast", static_cast<float>(p.contrast));
        const int next = 1 - gl.current;
        gl.targets[next]->Bind();
        glDrawBuffers(2, drawBuffers);
        state->vtkglViewport(0, 0, w, h);
        gl.images[gl.current]->Activate();
        program->SetUniformi("images", gl.images[gl.current]->GetTextureUnit());
        const int k = tfd::IBFVPatternOfStep(++gl.steps, p.numberOfPatterns);
        program->SetUniformf("pattern", (k + 0.5f) / p.numberOfPatterns);
        step.Render();
        gl.images[gl.current]->Deactivate();
        gl.current = next;
      }
      ++gl.frame;
    }
    gl.directions->Deactivate();
    gl.motion->Deactivate();
    gl.noise->Deactivate();
  }
  state->PopFramebufferBindings();
  return true;
}

bool tfdIBFVSurfacePass::StepOnCPU(vtkRenderer* ren, vtkActor* act, const tfd::IBFVParameters& p,
  bool animate, bool built, std::string& error)
{
  // The CPU path (tfd::IBFVSurfaceSimulation) runs the same frames as the passes above would,
  // and its picture replaces theirs in the 8-bit texture the mapper draws with.
  Internals& gl = *this->GL;
  const tfd::IBFVView view = tfdIBFVViewOf(ren, act);
  const int w = view.width, h = view.height;
  if (w < 2 || h < 2)
  {
    error = "the renderer's viewport is empty";
    return false;
  }
  const bool resized = built || w != gl.width || h != gl.height;
  const bool viewChanged = resized || !gl.haveView || !(view == gl.view);
  if (resized)
  {
    gl.ReleaseViewport(gl.window);
    gl.picture = Texture2D(gl.window, w, h, GL_R8, GL_RED, 1, VTK_UNSIGNED_CHAR, nullptr, true);
    if (!gl.picture)
    {
      error = "this OpenGL context cannot hold the IBFV picture";
      return false;
    }
    gl.width = w;
    gl.height = h;
    gl.frame = -static_cast<long long>(p.warmUpFrames);
  }
  gl.SetViewport(ren);
  if (viewChanged)
  {
    try
    {
      gl.cpu->SetView(view);
    }
    catch (const tfd::Error& e)
    {
      error = e.what();
      return false;
    }
    gl.view = view;
    gl.haveView = true;
  }
  const int frames = resized ? p.warmUpFrames : ((animate || viewChanged) ? 1 : 0);
  if (frames > 0 || resized)
  {
    gl.cpu->Advance(frames);
    gl.frame += frames;
    gl.composed.resize(static_cast<std::size_t>(w) * h);
    gl.cpu->Compose(gl.composed.data());
    vtkOpenGLState* state = gl.window->GetState();
    state->vtkglPixelStorei(GL_UNPACK_ALIGNMENT, 1); // rows of any width
    const bool made = gl.picture->Create2DFromRaw(static_cast<unsigned int>(w),
      static_cast<unsigned int>(h), 1, VTK_UNSIGNED_CHAR, gl.composed.data());
    state->vtkglPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    if (!made)
    {
      error = "this OpenGL context cannot hold the IBFV picture";
      return false;
    }
  }
  return true;
}

void tfdIBFVSurfacePass::ReplaceShaderValues(std::string& fs)
{
  vtkShaderProgram::Substitute(fs, "//VTK::Light::Dec", tfdIBFVSurfaceScreenFragmentDec);
  vtkShaderProgram::Substitute(fs, "//VTK::Light::Impl", tfdIBFVSurfaceScreenFragmentImpl);
}

void tfdIBFVSurfacePass::SetShaderParameters(vtkShaderProgram* program)
{
  Internals& gl = *this->GL;
  if (!gl.picture || !program)
  {
    return;
  }
  gl.picture->Activate();
  program->SetUniformi("ibfvPicture", gl.picture->GetTextureUnit());
  program->SetUniform4f("ibfvViewport", gl.viewport);
}

void tfdIBFVSurfacePass::Finish()
{
  if (this->GL->picture)
  {
    this->GL->picture->Deactivate();
  }
}
