#pragma once
// The 3D viewport: a Qt 6 QOpenGLWidget that hosts a VTK render window.
//
// Debian's VTK 9.1 ships its Qt widget built against Qt 5, which cannot share a process with
// Qt 6, so this is our own small adapter doing what VTK's QVTKOpenGLNativeWidget does
// (design note QT6-VTK.md, "The adapter, in steps"): VTK renders into its own framebuffer inside the
// widget's GL context, paintGL copies that image into the widget's framebuffer, and Qt's input
// events are forwarded to a VTK interactor with a trackball-camera style.
//
// No VTK header is included here (VTK is private to ui/); vtkRenderer is only forward-declared
// for the ui classes that put content into the scene (see cloud_view.h).

#include <memory>

#include <QColor>
#include <QOpenGLWidget>
#include <QString>

class vtkRenderer;

namespace colorscan::ui {

// Something too big to draw in one paint (a cloud of millions of points under software
// OpenGL takes about a second): it is split into passes, each a random share of the whole, so
// pass 0 alone already shows the whole shape (the level of detail while the camera moves) and
// each further pass adds to the picture without clearing it.
class ProgressiveLayer {
 public:
  virtual ~ProgressiveLayer() = default;
  virtual int PassCount() const = 0;
  // Makes only pass `pass` visible; kAllPasses makes every pass visible.
  static constexpr int kAllPasses = -1;
  virtual void ShowPass(int pass) = 0;
};

enum class StandardView { kFront, kBack, kLeft, kRight, kTop, kBottom, kIsometric };

class VtkViewport : public QOpenGLWidget {
  Q_OBJECT

 public:
  // Sets the default QSurfaceFormat VTK needs (OpenGL 3.2 core, RGBA8, depth 24, no
  // multisampling: antialiasing, if any, belongs in VTK's own framebuffer).
  // Call it before the QApplication is constructed, in main() and in GUI tests.
  static void SetDefaultSurfaceFormat();

  explicit VtkViewport(QWidget* parent = nullptr);
  ~VtkViewport() override;

  VtkViewport(const VtkViewport&) = delete;
  VtkViewport& operator=(const VtkViewport&) = delete;

  // The scene's one renderer. Owned by the viewport; valid for the viewport's lifetime.
  // After changing the scene call update() to get it drawn.
  vtkRenderer* renderer() const;

  // Fits the camera to everything visible, at the next paint (when the widget's size, and so
  // the aspect ratio, is known).
  void ResetCamera();
  // Looks at the scene from one of the standard directions (world axes, z up), fitted.
  void SetStandardView(StandardView view);

  // The scene changed (content, style): everything is drawn again from pass 0 at the next
  // paint. (A plain update() only repaints what is there or continues a progressive picture.)
  void RedrawAll();

  // At most one progressive layer (not owned; null for none). Everything else in the scene is
  // drawn whole at every paint.
  void SetProgressiveLayer(ProgressiveLayer* layer);
  // True when every pass of the progressive layer is in the picture (or there is none).
  bool progressive_complete() const;

  // Saves what the viewport shows (in device pixels) as a PNG. Throws core::RuntimeError
  // naming the file when it cannot be written.
  void SaveScreenshot(const QString& path);

  void SetBackgroundColor(const QColor& color);
  QColor background_color() const;

  // How many times VTK has rendered the scene; tests use it to see that renders are batched.
  int render_count() const;

 protected:
  void initializeGL() override;
  void resizeGL(int width, int height) override;
  void paintGL() override;
  bool event(QEvent* event) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace colorscan::ui
