#pragma once
/// @file vtk_view_widget.h
/// A widget that hosts a VTK render window (vtkGenericOpenGLRenderWindow) and a
/// trackball-camera interactor. Debian's VTK Qt module is built against Qt5, so tofmpi has its
/// own Qt6 host. The OpenGL surface is a QOpenGLWindow embedded with
/// QWidget::createWindowContainer, not a QOpenGLWidget: with a QOpenGLWidget every repaint of
/// any widget composes the whole top-level window through OpenGL, which on software OpenGL
/// (llvmpipe, 2 cores) cost 20-40 ms per repaint of a 1600 x 900 studio window. VTK renders
/// into its own framebuffers inside the window's context during paintGL, and the result is
/// blitted into the window's framebuffer. Rendering happens only through update(); the
/// interactor's render requests are turned into update() calls. Mouse events of the embedded
/// window are handled by this widget; it never takes the keyboard focus from the top-level
/// window, so that the window's shortcuts keep working after a click in the 3D view.

#include <QImage>
#include <QSurfaceFormat>
#include <QWidget>

#include <vtkSmartPointer.h>

class vtkCallbackCommand;
class vtkGenericOpenGLRenderWindow;
class vtkGenericRenderWindowInteractor;
class vtkInteractorStyle;
class vtkObject;
class vtkRenderer;

namespace tofmpi::gui {

class VtkGlWindow;

class VtkViewWidget : public QWidget {
    Q_OBJECT
public:
    explicit VtkViewWidget(QWidget* parent = nullptr);
    ~VtkViewWidget() override;

    /// Schedules a render (hides QWidget::update(), which would not repaint the GL window).
    void update();
    /// The last rendered frame as drawn (no new render).
    QImage grabFramebuffer();
    /// An image of `window` (a top-level widget) with the content of every visible
    /// VtkViewWidget inside it painted in place (QWidget::grab() leaves embedded OpenGL
    /// windows black).
    static QImage grabWithViews(QWidget* window);

    /// The surface format VTK needs: OpenGL 3.2 core, depth 24, stencil 8, no multisampling.
    static QSurfaceFormat vtkSurfaceFormat();

    /// The scene's renderer (layer 0).
    vtkRenderer* renderer() const;
    vtkGenericOpenGLRenderWindow* renderWindow() const;
    vtkGenericRenderWindowInteractor* interactor() const;

    /// Renders now and returns the view's image, alpha forced to opaque.
    QImage grabImage();
    /// Milliseconds the last VTK Render() call took (0 before the first one).
    double lastRenderMs() const { return lastRenderMs_; }
    /// Number of frames VTK has rendered into this widget.
    int renderCount() const { return renderCount_; }

Q_SIGNALS:
    /// Emitted after each VTK render, with its duration.
    void rendered(double milliseconds);

protected:
    friend class VtkGlWindow;
    virtual void initializeGL();
    virtual void paintGL();
    virtual void resizeGL(int w, int h);
    void makeCurrent();
    void doneCurrent();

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

    VtkGlWindow* gl_ = nullptr;      ///< the embedded OpenGL window (owned by its container)
    QWidget* container_ = nullptr;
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
