#include "ui/viewport/vtk_viewport.h"

// This file calls no OpenGL function itself, only VTK's GL state tracker (vtkOpenGLState),
// and takes the GL constants from Qt's GL headers (pulled in by QOpenGLWidget). So VTK's glew
// header is never mixed with Qt's GL headers, which breaks when Qt's come first.
#include <QFile>
#include <QImage>
#include <QOpenGLContext>
#include <QSurfaceFormat>
#include <QTimer>
#include <QtMath>

#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkNew.h>
#include <vtkOpenGLState.h>
#include <vtkRenderer.h>

#include "core/common/errors.h"
#include "ui/viewport/qt_to_vtk_events.h"

namespace colorscan::ui {
namespace {

// A dark blue-grey: colored points stand out, black or dark points stay visible.
const QColor kDefaultBackground(38, 41, 48);

}  // namespace

// Everything VTK, behind the header. The numbers in the comments are the steps of
// design note QT6-VTK.md, "The adapter, in steps".
struct VtkViewport::Impl {
  explicit Impl(VtkViewport* owner);
  ~Impl();

  void ConnectWindowObservers();
  void ConnectInteractor();

  // VTK's questions about the GL context, answered with the widget's context (step 2).
  void OnMakeCurrent(vtkObject*, unsigned long, void*);
  void OnIsCurrent(vtkObject*, unsigned long, void* is_current);
  void OnSupportsOpenGL(vtkObject*, unsigned long, void* supported);
  void OnIsDirect(vtkObject*, unsigned long, void* direct) { *static_cast<int*>(direct) = 1; }
  // VTK finished a frame outside paintGL (someone called Render()): show it through Qt.
  void OnFrame(vtkObject*, unsigned long, void*);
  void OnRenderEnd(vtkObject*, unsigned long, void*) { ++render_count; }
  // The interactor style wants a render: batch it into Qt's next paint (step 6).
  // (Not widget->RedrawAll(): this already runs while the Impl is being built.)
  void OnInteractorRender(vtkObject*, unsigned long, void*) {
    redraw_all = true;
    widget->update();
  }
  bool OnChar(vtkObject*, unsigned long, void*);

  void InitializeForContext();    // step 3
  void ReleaseContextResources();
  void Resize(int width, int height);  // step 4
  void Paint();                        // step 5
  void RenderScene();
  // Which pass of the progressive layer this paint draws; -1: nothing new to draw.
  int ChoosePass();
  void ScheduleNextPass();
  void BlitIntoWidget(vtkOpenGLState& state);

  VtkViewport* widget;
  vtkNew<vtkGenericOpenGLRenderWindow> window;
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkGenericRenderWindowInteractor> interactor;
  vtkNew<vtkInteractorStyleTrackballCamera> style;
  QtToVtkEvents events;
  QMetaObject::Connection context_connection;
  bool painting = false;
  bool camera_reset_pending = false;
  int render_count = 0;

  // Progressive drawing (see ProgressiveLayer): what is in VTK's framebuffer now.
  ProgressiveLayer* layer = nullptr;
  bool redraw_all = true;          // the scene changed since the picture was started
  bool continue_requested = false; // the refinement timer asked for the next pass
  int next_pass = 0;
  vtkMTimeType drawn_camera_time = 0;
  int drawn_size_px[2] = {0, 0};
};

VtkViewport::Impl::Impl(VtkViewport* owner) : widget(owner) {
  // No GL context exists before initializeGL: until then Render() must do nothing (step 2).
  window->SetReadyForRendering(false);
  // VTK renders into its own framebuffer and leaves it there; paintGL copies it into Qt's.
  window->SetFrameBlitModeToNoBlit();
  // No multisampling: points are drawn as squares, and llvmpipe pays dearly for it.
  window->SetMultiSamples(0);
  window->AddRenderer(renderer);
  ConnectWindowObservers();
  ConnectInteractor();
}

VtkViewport::Impl::~Impl() {
  // The widget is being destroyed: VTK's teardown must not call back into it.
  interactor->RemoveAllObservers();
  window->RemoveAllObservers();
}

void VtkViewport::Impl::ConnectWindowObservers() {
  window->AddObserver(vtkCommand::WindowMakeCurrentEvent, this, &Impl::OnMakeCurrent);
  window->AddObserver(vtkCommand::WindowIsCurrentEvent, this, &Impl::OnIsCurrent);
  window->AddObserver(vtkCommand::WindowSupportsOpenGLEvent, this, &Impl::OnSupportsOpenGL);
  window->AddObserver(vtkCommand::WindowIsDirectEvent, this, &Impl::OnIsDirect);
  window->AddObserver(vtkCommand::WindowFrameEvent, this, &Impl::OnFrame);
  window->AddObserver(vtkCommand::EndEvent, this, &Impl::OnRenderEnd);
}

void VtkViewport::Impl::ConnectInteractor() {
  interactor->SetRenderWindow(window);
  interactor->SetInteractorStyle(style);
  // The style's Render() calls then only raise RenderEvent, which becomes update(): the
  // many renders a drag asks for become one per Qt paint.
  interactor->EnableRenderOff();
  interactor->AddObserver(vtkCommand::RenderEvent, this, &Impl::OnInteractorRender);
  // Ahead of the style (higher priority), so that OnChar can swallow keys.
  interactor->AddObserver(vtkCommand::CharEvent, this, &Impl::OnChar, 1.0f);
  interactor->Initialize();
}

// QOpenGLWidget::makeCurrent() also binds the widget's framebuffer, behind the back of VTK's
// GL state cache, and VTK calls MakeCurrent in the middle of its own work (e.g. between
// binding its framebuffer and attaching textures to it, which then land in Qt's). So the
// context is only switched when it is not current already.
void VtkViewport::Impl::OnMakeCurrent(vtkObject*, unsigned long, void*) {
  if (QOpenGLContext::currentContext() != widget->context()) widget->makeCurrent();
}

void VtkViewport::Impl::OnIsCurrent(vtkObject*, unsigned long, void* is_current) {
  const QOpenGLContext* context = widget->context();
  *static_cast<bool*>(is_current) =
      context != nullptr && QOpenGLContext::currentContext() == context;
}

void VtkViewport::Impl::OnSupportsOpenGL(vtkObject*, unsigned long, void* supported) {
  const QOpenGLContext* context = widget->context();
  *static_cast<int*>(supported) = (context != nullptr && context->isValid()) ? 1 : 0;
}

void VtkViewport::Impl::OnFrame(vtkObject*, unsigned long, void*) {
  if (painting) return;
  redraw_all = true;
  widget->update();
}

// The style's 'e'/'q' leave VTK's own event loop (there is none here, Qt runs the loop) and
// '3' turns on stereo, which needs a stereo framebuffer Qt did not ask for. Returning true
// stops the event before the style sees it.
bool VtkViewport::Impl::OnChar(vtkObject*, unsigned long, void*) {
  switch (interactor->GetKeyCode()) {
    case 'e': case 'E': case 'q': case 'Q': case '3':
      return true;
    default:
      return false;
  }
}

void VtkViewport::Impl::InitializeForContext() {
  // initializeGL runs again when Qt recreates the context (e.g. after reparenting).
  QObject::disconnect(context_connection);
  context_connection = QObject::connect(widget->context(), &QOpenGLContext::aboutToBeDestroyed,
                                        widget, [this] { ReleaseContextResources(); });
  window->SetOwnContext(false);
  window->SetReadyForRendering(true);
  window->InitializeFromCurrentContext();
}

// Frees VTK's GL objects (buffers, shaders, framebuffers) while their context still exists.
void VtkViewport::Impl::ReleaseContextResources() {
  if (!window->GetReadyForRendering()) return;
  widget->makeCurrent();
  window->Finalize();
  window->SetReadyForRendering(false);
}

void VtkViewport::Impl::Resize(int width, int height) {
  // Qt gives device-independent pixels; VTK's window and events work in device pixels.
  const double ratio = widget->devicePixelRatioF();
  const int width_px = qRound(width * ratio);
  const int height_px = qRound(height * ratio);
  interactor->UpdateSize(width_px, height_px);  // also resizes the render window
  window->SetScreenSize(width_px, height_px);
  window->SetDPI(qRound(72 * ratio));  // VTK's 72 dpi is one device-independent pixel
}

void VtkViewport::Impl::Paint() {
  if (!window->GetReadyForRendering()) return;
  painting = true;
  if (camera_reset_pending) {
    if (layer != nullptr) layer->ShowPass(ProgressiveLayer::kAllPasses);  // fit to all of it
    renderer->ResetCamera();
    camera_reset_pending = false;
  }
  vtkOpenGLState& state = *window->GetState();
  // Qt changed GL state behind the back of VTK's cache: re-read it, and save it for Qt.
  state.Reset();
  state.Push();
  // VTK's own depth test (its window's initial state), not the GL default Qt leaves: with
  // less-or-equal the overlay's markers, drawn last, win over points at their very depth.
  state.vtkglDepthFunc(GL_LEQUAL);
  RenderScene();
  BlitIntoWidget(state);
  state.Pop();
  painting = false;
}

// Without a layer of several passes every paint renders everything. With one, a paint after a
// change (camera, size, content) renders pass 0 over a cleared picture, and each paint the
// refinement timer asks for adds one more pass on top (VTK's erase turned off, so colors and
// depth stay): no paint renders more than one pass, so none blocks input for long.
void VtkViewport::Impl::RenderScene() {
  if (layer == nullptr || layer->PassCount() <= 1) {
    if (layer != nullptr) layer->ShowPass(ProgressiveLayer::kAllPasses);
    renderer->EraseOn();
    window->Render();
    redraw_all = false;
    next_pass = layer ? layer->PassCount() : 0;
    return;
  }
  const int pass = ChoosePass();
  continue_requested = false;
  if (pass < 0) return;  // the picture is complete and nothing changed: show it again
  renderer->SetErase(pass == 0 ? 1 : 0);
  layer->ShowPass(pass);
  window->Render();
  renderer->EraseOn();
  redraw_all = false;
  next_pass = pass + 1;
  drawn_camera_time = renderer->GetActiveCamera()->GetMTime();
  const int* size_px = window->GetSize();
  drawn_size_px[0] = size_px[0];
  drawn_size_px[1] = size_px[1];
  if (next_pass < layer->PassCount()) ScheduleNextPass();
}

int VtkViewport::Impl::ChoosePass() {
  const int* size_px = window->GetSize();
  const bool changed = redraw_all ||
                       renderer->GetActiveCamera()->GetMTime() != drawn_camera_time ||
                       size_px[0] != drawn_size_px[0] || size_px[1] != drawn_size_px[1];
  if (changed) return 0;
  if (continue_requested && next_pass < layer->PassCount()) return next_pass;
  return -1;
}

// Through the event loop, so that input waiting since the last paint is handled first.
void VtkViewport::Impl::ScheduleNextPass() {
  QTimer::singleShot(0, widget, [this] {
    continue_requested = true;
    widget->update();
  });
}

void VtkViewport::Impl::BlitIntoWidget(vtkOpenGLState& state) {
  // Qt's framebuffer is an FBO of its own, not framebuffer 0 (and VTK 9.1 has no
  // SetDefaultFrameBufferId), so bind it as the draw target for VTK's blit.
  state.vtkglBindFramebuffer(GL_DRAW_FRAMEBUFFER, widget->defaultFramebufferObject());
  const int* size_px = window->GetSize();
  window->BlitDisplayFramebuffer(0, 0, 0, size_px[0], size_px[1], 0, 0, size_px[0], size_px[1],
                                 GL_COLOR_BUFFER_BIT, GL_NEAREST);
  // VTK leaves alpha as it rendered it (0 where the background is); Qt composes the widget
  // with that alpha and grabFramebuffer() returns it. The picture is opaque: alpha 1.
  state.vtkglColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
  state.vtkglClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  state.vtkglClear(GL_COLOR_BUFFER_BIT);
}

void VtkViewport::SetDefaultSurfaceFormat() {
  QSurfaceFormat format;
  format.setRenderableType(QSurfaceFormat::OpenGL);
  format.setVersion(3, 2);
  format.setProfile(QSurfaceFormat::CoreProfile);
  format.setRedBufferSize(8);
  format.setGreenBufferSize(8);
  format.setBlueBufferSize(8);
  format.setAlphaBufferSize(8);
  format.setDepthBufferSize(24);
  format.setStencilBufferSize(0);
  format.setSamples(0);
  format.setSwapBehavior(QSurfaceFormat::DoubleBuffer);
  QSurfaceFormat::setDefaultFormat(format);
}

VtkViewport::VtkViewport(QWidget* parent)
    : QOpenGLWidget(parent), impl_(std::make_unique<Impl>(this)) {
  setFocusPolicy(Qt::StrongFocus);  // key events for VTK's style
  setMouseTracking(true);           // moves without a button, for hover and picking later
  SetBackgroundColor(kDefaultBackground);
}

VtkViewport::~VtkViewport() {
  // QOpenGLWidget destroys the context after this body, when impl_ is gone: stop listening,
  // free VTK's GL objects now, and delete VTK's objects while the context is current.
  QObject::disconnect(impl_->context_connection);
  const bool had_context = impl_->window->GetReadyForRendering();
  impl_->ReleaseContextResources();
  impl_.reset();
  if (had_context) doneCurrent();
}

vtkRenderer* VtkViewport::renderer() const { return impl_->renderer; }

void VtkViewport::ResetCamera() {
  impl_->camera_reset_pending = true;
  RedrawAll();
}

void VtkViewport::SetStandardView(StandardView view) {
  // Direction from the focal point to the camera, and the up direction (z up: the rig's
  // support plane is horizontal).
  double to_camera[3] = {0, -1, 0}, up[3] = {0, 0, 1};
  switch (view) {
    case StandardView::kFront: to_camera[1] = -1; break;
    case StandardView::kBack: to_camera[1] = 1; break;
    case StandardView::kLeft: to_camera[0] = -1; to_camera[1] = 0; break;
    case StandardView::kRight: to_camera[0] = 1; to_camera[1] = 0; break;
    case StandardView::kTop: to_camera[1] = 0; to_camera[2] = 1; up[1] = 1; up[2] = 0; break;
    case StandardView::kBottom: to_camera[1] = 0; to_camera[2] = -1; up[1] = -1; up[2] = 0; break;
    case StandardView::kIsometric: to_camera[0] = 1; to_camera[1] = -1; to_camera[2] = 1; break;
  }
  vtkCamera* camera = impl_->renderer->GetActiveCamera();
  camera->SetFocalPoint(0, 0, 0);
  camera->SetPosition(to_camera);
  camera->SetViewUp(up);
  ResetCamera();
}

void VtkViewport::RedrawAll() {
  impl_->redraw_all = true;
  update();
}

void VtkViewport::SetProgressiveLayer(ProgressiveLayer* layer) {
  impl_->layer = layer;
  RedrawAll();
}

bool VtkViewport::progressive_complete() const {
  return impl_->layer == nullptr ||
         (!impl_->redraw_all && impl_->next_pass >= impl_->layer->PassCount());
}

void VtkViewport::SaveScreenshot(const QString& path) {
  const QImage image = grabFramebuffer();
  if (image.isNull() || !image.save(path, "PNG")) {
    throw core::RuntimeError("could not write the screenshot " +
                             QFile::encodeName(path).toStdString());
  }
}

void VtkViewport::SetBackgroundColor(const QColor& color) {
  impl_->renderer->SetBackground(color.redF(), color.greenF(), color.blueF());
  RedrawAll();
}

QColor VtkViewport::background_color() const {
  const double* rgb = impl_->renderer->GetBackground();
  return QColor::fromRgbF(static_cast<float>(rgb[0]), static_cast<float>(rgb[1]),
                          static_cast<float>(rgb[2]));
}

int VtkViewport::render_count() const { return impl_->render_count; }

void VtkViewport::initializeGL() { impl_->InitializeForContext(); }

void VtkViewport::resizeGL(int width, int height) { impl_->Resize(width, height); }

void VtkViewport::paintGL() { impl_->Paint(); }

bool VtkViewport::event(QEvent* event) {
  // impl_ is gone while QOpenGLWidget's destructor runs, which may still deliver events.
  if (impl_) impl_->events.Forward(*event, devicePixelRatioF(), *impl_->interactor);
  return QOpenGLWidget::event(event);
}

}  // namespace colorscan::ui
