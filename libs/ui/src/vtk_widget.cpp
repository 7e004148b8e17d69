// glew must come before any header that pulls in gl.h (Qt's OpenGL widget does)
#include <vtk_glew.h>

// qt warns that its GL helpers are unusable after glew; this file uses none of
// them, and CMake builds it with -Wno-cpp
#include "bondsim/ui/vtk_widget.h"

#include <QMouseEvent>
#include <QOpenGLContext>
#include <QWheelEvent>

#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkOpenGLFramebufferObject.h>
#include <vtkOpenGLState.h>
#include <vtkProp.h>
#include <vtkPropCollection.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <utility>

#include "bondsim/render/rgb_image.h"

namespace bondsim::ui {

namespace {

// makes the widget's GL context current when VTK asks for it
void onMakeCurrent(vtkObject*, unsigned long, void* clientData, void*) {
  auto* widget = static_cast<VtkWidget*>(clientData);
  if (QOpenGLContext* ctx = widget->context()) ctx->makeCurrent(ctx->surface());
}

// answers VTK's "is the context current?" query
void onIsCurrent(vtkObject*, unsigned long, void* clientData, void* callData) {
  auto* widget = static_cast<VtkWidget*>(clientData);
  *static_cast<bool*>(callData) =
      widget->context() != nullptr && QOpenGLContext::currentContext() == widget->context();
}

}  // namespace

VtkWidget::VtkWidget(QWidget* parent)
    : QOpenGLWidget(parent),
      window_(vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New()),
      interactor_(vtkSmartPointer<vtkGenericRenderWindowInteractor>::New()),
      renderer_(vtkSmartPointer<vtkRenderer>::New()) {
  window_->AddRenderer(renderer_);
  window_->SetReadyForRendering(false);
  window_->SetFrameBlitModeToNoBlit();
  interactor_->SetRenderWindow(window_);
  auto style = vtkSmartPointer<vtkInteractorStyleTrackballCamera>::New();
  interactor_->SetInteractorStyle(style);
  window_->SetInteractor(interactor_);

  auto makeCurrent = vtkSmartPointer<vtkCallbackCommand>::New();
  makeCurrent->SetClientData(this);
  makeCurrent->SetCallback(onMakeCurrent);
  window_->AddObserver(vtkCommand::WindowMakeCurrentEvent, makeCurrent);
  auto isCurrent = vtkSmartPointer<vtkCallbackCommand>::New();
  isCurrent->SetClientData(this);
  isCurrent->SetCallback(onIsCurrent);
  window_->AddObserver(vtkCommand::WindowIsCurrentEvent, isCurrent);

  setFocusPolicy(Qt::StrongFocus);
  setMouseTracking(false);
  setMinimumSize(64, 64);
  // renderNow() leaves a frame in the framebuffer that paintGL may show without redrawing
  setUpdateBehavior(QOpenGLWidget::PartialUpdate);
}

VtkWidget::~VtkWidget() {
  // ~QOpenGLWidget destroys the context after this object is gone: its aboutToBeDestroyed must
  // no longer reach the slot of initializeGL, which would call into a destroyed VtkWidget
  if (QOpenGLContext* c = context()) disconnect(c, nullptr, this, nullptr);
  makeCurrent();
  cleanupGL();
  doneCurrent();
}

vtkRenderer* VtkWidget::renderer() const {
  return renderer_;
}

vtkGenericOpenGLRenderWindow* VtkWidget::renderWindow() const {
  return window_;
}

void VtkWidget::cleanupGL() {
  if (window_ && context() != nullptr) {
    window_->ReleaseGraphicsResources(window_);
  }
}

void VtkWidget::initializeGL() {
  connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, [this] {
    makeCurrent();
    cleanupGL();
    doneCurrent();
  });
  window_->GetState()->Reset();
  window_->GetState()->vtkglDepthFunc(GL_LEQUAL);
  window_->SetForceMaximumHardwareLineWidth(1);
  window_->SetReadyForRendering(true);
  window_->SetOwnContext(0);
  window_->OpenGLInitContext();
  interactor_->Initialize();
  // renders requested outside paintGL (e.g. by the trackball style) are
  // skipped; every forwarded event schedules a repaint instead
  window_->SetReadyForRendering(false);
}

void VtkWidget::resizeGL(int width, int height) {
  rendered_ = false;  // a new framebuffer
  const double dpr = devicePixelRatioF();
  const int w = static_cast<int>(width * dpr);
  const int h = static_cast<int>(height * dpr);
  window_->SetSize(w, h);
  interactor_->SetSize(w, h);
}

void VtkWidget::paintGL() {
  // renderNow() drew this very scene already: just let Qt compose it
  if (rendered_ && renderedStamp_ == sceneStamp()) {
    rendered_ = false;
    return;
  }
  rendered_ = false;
  renderFrame();
}

bool VtkWidget::renderNow() {
  if (!isVisible() || !isValid()) return false;
  makeCurrent();  // binds the widget's framebuffer
  renderFrame();
  glFlush();
  doneCurrent();
  rendered_ = true;
  renderedStamp_ = sceneStamp();
  update();
  return true;
}

std::uint64_t VtkWidget::sceneStamp() const {
  // anything that makes the picture look different moves one of these modification times
  vtkMTimeType stamp = std::max(renderer_->GetMTime(), renderer_->GetActiveCamera()->GetMTime());
  stamp = std::max(stamp, window_->GetMTime());
  vtkPropCollection* props = renderer_->GetViewProps();
  vtkCollectionSimpleIterator it;
  props->InitTraversal(it);
  while (vtkProp* prop = props->GetNextProp(it)) stamp = std::max(stamp, prop->GetRedrawMTime());
  return stamp;
}

void VtkWidget::renderFrame() {
  const auto start = std::chrono::steady_clock::now();
  vtkOpenGLState* state = window_->GetState();
  state->Reset();
  state->Push();
  state->vtkglDepthFunc(GL_LEQUAL);
  window_->SetReadyForRendering(true);
  interactor_->Render();

  // copy VTK's framebuffer into the one Qt composes
  state->vtkglBindFramebuffer(GL_DRAW_FRAMEBUFFER, defaultFramebufferObject());
  const GLenum buffers[] = {GL_COLOR_ATTACHMENT0};
  glDrawBuffers(1, buffers);
  const int* last = window_->GetRenderFramebuffer()->GetLastSize();
  const double dpr = devicePixelRatioF();
  const int W = static_cast<int>(width() * dpr);
  const int H = static_cast<int>(height() * dpr);
  window_->BlitDisplayFramebuffer(0, 0, 0, last[0], last[1], 0, 0, W, H, GL_COLOR_BUFFER_BIT,
                                  GL_LINEAR);
  // translucent actors leave alpha < 1, which Qt would composite; make it opaque
  state->vtkglColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
  state->vtkglClearColor(0.0, 0.0, 0.0, 1.0);
  state->vtkglClear(GL_COLOR_BUFFER_BIT);
  state->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  if (tap_) readBackForTap(W, H);
  state->Pop();
  window_->SetReadyForRendering(false);
  lastFrameMs_ =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

void VtkWidget::armFrameTap(FrameTap tap) {
  tap_ = std::move(tap);
}

void VtkWidget::disarmFrameTap() {
  tap_ = nullptr;
}

void VtkWidget::readBackForTap(int width, int height) {
  // the frame as Qt will show it: the widget's own framebuffer, bottom row first
  window_->GetState()->vtkglBindFramebuffer(GL_READ_FRAMEBUFFER, defaultFramebufferObject());
  window_->GetState()->vtkglReadBuffer(GL_COLOR_ATTACHMENT0);
  render::RgbImage frame(width, height);
  std::vector<std::uint8_t>& bytes = frame.bytes();
  window_->GetState()->vtkglPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, bytes.data());
  // flip to rows top to bottom
  const std::size_t row = static_cast<std::size_t>(width) * 3;
  std::vector<std::uint8_t> swap(row);
  for (int y = 0; y < height / 2; ++y) {
    std::uint8_t* top = bytes.data() + static_cast<std::size_t>(y) * row;
    std::uint8_t* bottom = bytes.data() + static_cast<std::size_t>(height - 1 - y) * row;
    std::memcpy(swap.data(), top, row);
    std::memcpy(top, bottom, row);
    std::memcpy(bottom, swap.data(), row);
  }
  FrameTap tap = std::move(tap_);  // one shot; the tap may arm the next one
  tap_ = nullptr;
  tap(frame);
}

void VtkWidget::forwardMouse(QMouseEvent* event, unsigned long vtkEventId) {
  const double dpr = devicePixelRatioF();
  const QPointF p = event->position();
  const bool ctrl = (event->modifiers() & Qt::ControlModifier) != 0;
  const bool shift = (event->modifiers() & Qt::ShiftModifier) != 0;
  interactor_->SetEventInformationFlipY(static_cast<int>(p.x() * dpr),
                                        static_cast<int>(p.y() * dpr), ctrl, shift);
  interactor_->InvokeEvent(vtkEventId, event);
  update();
}

void VtkWidget::mousePressEvent(QMouseEvent* event) {
  switch (event->button()) {
    case Qt::LeftButton:
      forwardMouse(event, vtkCommand::LeftButtonPressEvent);
      break;
    case Qt::MiddleButton:
      forwardMouse(event, vtkCommand::MiddleButtonPressEvent);
      break;
    case Qt::RightButton:
      forwardMouse(event, vtkCommand::RightButtonPressEvent);
      break;
    default:
      QOpenGLWidget::mousePressEvent(event);
  }
}

void VtkWidget::mouseReleaseEvent(QMouseEvent* event) {
  switch (event->button()) {
    case Qt::LeftButton:
      forwardMouse(event, vtkCommand::LeftButtonReleaseEvent);
      break;
    case Qt::MiddleButton:
      forwardMouse(event, vtkCommand::MiddleButtonReleaseEvent);
      break;
    case Qt::RightButton:
      forwardMouse(event, vtkCommand::RightButtonReleaseEvent);
      break;
    default:
      QOpenGLWidget::mouseReleaseEvent(event);
  }
}

void VtkWidget::mouseMoveEvent(QMouseEvent* event) {
  forwardMouse(event, vtkCommand::MouseMoveEvent);
}

void VtkWidget::wheelEvent(QWheelEvent* event) {
  const double dpr = devicePixelRatioF();
  const QPointF p = event->position();
  interactor_->SetEventInformationFlipY(static_cast<int>(p.x() * dpr),
                                        static_cast<int>(p.y() * dpr));
  const int delta = event->angleDelta().y();
  if (delta > 0) interactor_->InvokeEvent(vtkCommand::MouseWheelForwardEvent, event);
  if (delta < 0) interactor_->InvokeEvent(vtkCommand::MouseWheelBackwardEvent, event);
  update();
}

}  // namespace bondsim::ui
