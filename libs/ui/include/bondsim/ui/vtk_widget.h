#pragma once

#include <vtkSmartPointer.h>
#include <QOpenGLWidget>
#include <cstdint>
#include <functional>

class vtkGenericOpenGLRenderWindow;
class vtkGenericRenderWindowInteractor;
class vtkRenderer;

namespace bondsim::render {
class RgbImage;
}

namespace bondsim::ui {

/// A Qt 6 OpenGL widget that hosts a VTK render window, a renderer and a
/// trackball-camera interactor (Debian's QVTKOpenGLNativeWidget is Qt 5 only).
class VtkWidget : public QOpenGLWidget {
  Q_OBJECT

 public:
  /// Creates the widget with its own VTK window, renderer and interactor.
  explicit VtkWidget(QWidget* parent = nullptr);
  ~VtkWidget() override;

  /// The renderer that holds the scene's actors.
  vtkRenderer* renderer() const;
  /// The VTK render window drawn into this widget's framebuffer.
  vtkGenericOpenGLRenderWindow* renderWindow() const;
  /// Time the last paintGL took, in milliseconds.
  double lastFrameMilliseconds() const { return lastFrameMs_; }

  /// Receives a frame the widget has just drawn: its framebuffer in device pixels, row 0 at the
  /// top.
  using FrameTap = std::function<void(render::RgbImage& frame)>;
  /// Arms a one-shot tap: the next paintGL reads the drawn frame back and hands it to `tap`.
  /// Nothing is read back while no tap is armed. The tap runs inside paintGL with the GL context
  /// current: it should only take the frame (it may move it away) and must not throw.
  void armFrameTap(FrameTap tap);
  /// Drops a tap that is still waiting for a paint (e.g. the widget was hidden).
  void disarmFrameTap();
  /// True while a tap waits for the next paint.
  bool frameTapArmed() const { return static_cast<bool>(tap_); }
  /// Renders the scene into the widget's framebuffer at once, outside Qt's paint cycle (an armed
  /// tap gets the frame), and schedules its composition: the next paintGL shows this frame
  /// without rendering again unless the scene, camera or size changed meanwhile. False (nothing
  /// rendered) while the widget is hidden or has no GL context yet.
  bool renderNow();

 protected:
  void initializeGL() override;
  void resizeGL(int width, int height) override;
  void paintGL() override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;

 private:
  void forwardMouse(QMouseEvent* event, unsigned long vtkEventId);
  void cleanupGL();
  void readBackForTap(int width, int height);
  void renderFrame();
  std::uint64_t sceneStamp() const;

  vtkSmartPointer<vtkGenericOpenGLRenderWindow> window_;
  vtkSmartPointer<vtkGenericRenderWindowInteractor> interactor_;
  vtkSmartPointer<vtkRenderer> renderer_;
  double lastFrameMs_ = 0.0;         // ms
  FrameTap tap_;                     // armed until the next paintGL
  bool rendered_ = false;            // the framebuffer holds renderNow()'s frame, not yet composed
  std::uint64_t renderedStamp_ = 0;  // sceneStamp() of that frame
};

}  // namespace bondsim::ui
