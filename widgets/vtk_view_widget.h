#pragma once
/// @file vtk_view_widget.h
/// A QOpenGLWidget that hosts a VTK render window (vtkGenericOpenGLRenderWindow) and a
/// trackball-camera interactor. Debian's VTK Qt module is built against Qt5, so tofmpi has its
/// own Qt6 host: VTK renders into its own framebuffers inside Qt's context during paintGL, and
/// the result is blitted into the widget's framebuffer. Rendering happens only through
/// QWidget::update(); the interactor's render requests are turned into update() calls.

#include <QImage>
#include <QOpenGLWidget>
#include <QSurfaceFormat>

#include <vtkSmartPointer.h>

class vtkCallbackCommand;
class vtkGenericOpenGLRenderWindow;
class vtkGenericRenderWindowInteractor;
class vtkInteractorStyle;
class vtkObject;
class vtkRenderer;

namespace tofmpi::gui {

class VtkViewWidget : public QOpenGLWidget {
    Q_OBJECT
public:
    explicit VtkViewWidget(QWidget* parent = nullptr);
    ~VtkViewWidget() override;

    /// The surface format VTK needs: OpenGL 3.2 core, depth 24, stencil 8, no multisampling.
    static QSurfaceFormat vtkSurfaceFormat();

    /// The scene's renderer (layer 0).
    vtkRenderer* renderer() const;
    vtkGenericOpenGLRenderWindow* renderWindow() const;
    vtkGenericRenderWindowInteractor* interactor() const;

    /// Renders (if needed) and returns the widget's image, alpha forced to opaque.
    QImage grabImage();
    /// Milliseconds the last VTK Render() call took (0 before the first one).
    double lastRenderMs() const { return lastRenderMs_; }
    /// Number of frames VTK has rendered into this widget.
    int renderCount() const { return renderCount_; }

Q_SIGNALS:
    /// Emitted after each VTK render, with its duration.
    void rendered(double milliseconds);

protected:
    void initializeGL() override;
    void paintGL() override;
    void resizeGL(int w, int h) override;

    void mousePressEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void keyReleaseEvent(QKeyEvent* event) override;
    void enterEvent(QEnterEvent* event) override;
    void leaveEvent(QEvent* event) override;

private:
    static void onVtkEvent(vtkObject* caller, unsigned long eventId, void* clientData,
                           void* callData);
    void handleVtkEvent(vtkObject* caller, unsigned long eventId, void* callData);
    void releaseGraphics();
    void updateSize();
    void setEventPosition(const QPointF& pos, Qt::KeyboardModifiers mods, int repeat = 0);

    vtkSmartPointer<vtkGenericOpenGLRenderWindow> window_;
    vtkSmartPointer<vtkGenericRenderWindowInteractor> interactor_;
    vtkSmartPointer<vtkInteractorStyle> style_;
    vtkSmartPointer<vtkRenderer> renderer_;
    vtkSmartPointer<vtkCallbackCommand> callback_;
    bool initialized_ = false;
    double lastRenderMs_ = 0;
    int renderCount_ = 0;
};

} // namespace tofmpi::gui
