#include "vtk_view_widget.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLWindow>
#include <QPainter>
#include <QVBoxLayout>
#include <QWheelEvent>
#include <qopengl.h>

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkOpenGLState.h>
#include <vtkRenderer.h>

#include <cmath>

namespace tofmpi::gui {

namespace {

/// X11 key symbol names, as VTK's interactor styles expect them, for the keys that are not
/// plain printable characters.
const char* keySymbol(int key)
{
    switch (key) {
    case Qt::Key_Left: return "Left";
    case Qt::Key_Right: return "Right";
    case Qt::Key_Up: return "Up";
    case Qt::Key_Down: return "Down";
    case Qt::Key_PageUp: return "Prior";
    case Qt::Key_PageDown: return "Next";
    case Qt::Key_Home: return "Home";
    case Qt::Key_End: return "End";
    case Qt::Key_Return: return "Return";
    case Qt::Key_Enter: return "KP_Enter";
    case Qt::Key_Escape: return "Escape";
    case Qt::Key_Tab: return "Tab";
    case Qt::Key_Backspace: return "BackSpace";
    case Qt::Key_Delete: return "Delete";
    case Qt::Key_Space: return "space";
    case Qt::Key_Shift: return "Shift_L";
    case Qt::Key_Control: return "Control_L";
    case Qt::Key_Alt: return "Alt_L";
    case Qt::Key_Plus: return "plus";
    case Qt::Key_Minus: return "minus";
    default: return nullptr;
    }
}

} // namespace

/// The OpenGL window embedded in a VtkViewWidget: GL callbacks go to the widget, mouse and
/// wheel events are handled by the widget, keys go to the top-level window (its shortcuts).
class VtkGlWindow : public QOpenGLWindow {
public:
    explicit VtkGlWindow(VtkViewWidget* owner)
        : QOpenGLWindow(QOpenGLWindow::PartialUpdateBlit), owner_(owner)
    {
        setFormat(VtkViewWidget::vtkSurfaceFormat());
        setFlag(Qt::WindowDoesNotAcceptFocus);
    }

protected:
    void initializeGL() override { owner_->initializeGL(); }
    void resizeGL(int w, int h) override { owner_->resizeGL(w, h); }
    void paintGL() override { owner_->paintGL(); }
    bool event(QEvent* e) override
    {
        switch (e->type()) {
        case QEvent::MouseButtonPress:
        case QEvent::MouseButtonRelease:
        case QEvent::MouseButtonDblClick:
        case QEvent::MouseMove:
        case QEvent::Wheel:
        case QEvent::Enter:
        case QEvent::Leave:
            // The container fills the widget: window and widget coordinates are the same.
            return QCoreApplication::sendEvent(owner_, e);
        case QEvent::KeyPress:
        case QEvent::KeyRelease:
        case QEvent::ShortcutOverride:
            return QCoreApplication::sendEvent(owner_->window(), e);
        default:
            return QOpenGLWindow::event(e);
        }
    }

private:
    VtkViewWidget* owner_;
};

QSurfaceFormat VtkViewWidget::vtkSurfaceFormat()
{
    QSurfaceFormat fmt;
    fmt.setRenderableType(QSurfaceFormat::OpenGL);
    fmt.setVersion(3, 2);
    fmt.setProfile(QSurfaceFormat::CoreProfile);
    fmt.setSwapBehavior(QSurfaceFormat::DoubleBuffer);
    fmt.setRedBufferSize(8);
    fmt.setGreenBufferSize(8);
    fmt.setBlueBufferSize(8);
    fmt.setDepthBufferSize(24);
    fmt.setStencilBufferSize(8);
    fmt.setSamples(0);
    return fmt;
}

VtkViewWidget::VtkViewWidget(QWidget* parent) : QWidget(parent)
{
    setFocusPolicy(Qt::StrongFocus);
    setMinimumSize(64, 64);
    gl_ = new VtkGlWindow(this);
    container_ = QWidget::createWindowContainer(gl_, this);
    container_->setFocusPolicy(Qt::NoFocus);
    container_->setMinimumSize(16, 16);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(container_);

    callback_ = vtkSmartPointer<vtkCallbackCommand>::New();
    callback_->SetClientData(this);
    callback_->SetCallback(&VtkViewWidget::onVtkEvent);

    renderer_ = vtkSmartPointer<vtkRenderer>::New();
    window_ = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
    window_->SetMultiSamples(0); // 4x MSAA costs 2-3x the frame time on llvmpipe
    window_->AddRenderer(renderer_);
    window_->SetReadyForRendering(false);
    window_->SetFrameBlitModeToNoBlit();
    window_->AddObserver(vtkCommand::WindowMakeCurrentEvent, callback_);
    window_->AddObserver(vtkCommand::WindowIsCurrentEvent, callback_);
    window_->AddObserver(vtkCommand::WindowFrameEvent, callback_);

    interactor_ = vtkSmartPointer<vtkGenericRenderWindowInteractor>::New();
    interactor_->SetRenderWindow(window_);
    style_ = vtkSmartPointer<vtkInteractorStyleTrackballCamera>::New();
    interactor_->SetInteractorStyle(style_);
    interactor_->EnableRenderOff(); // render requests become RenderEvent -> update()
    interactor_->AddObserver(vtkCommand::RenderEvent, callback_);
    interactor_->AddObserver(vtkCommand::ExitEvent, callback_); // swallow 'q' / 'e'
    interactor_->Initialize();
}

VtkViewWidget::~VtkViewWidget()
{
    // The context may emit aboutToBeDestroyed from the window's destructor, when this object
    // is already gone: disconnect first, then clean up while the context is current.
    if (gl_->context())
        disconnect(gl_->context(), nullptr, this, nullptr);
    makeCurrent();
    releaseGraphics();
    if (interactor_) {
        interactor_->RemoveObserver(callback_);
        interactor_->SetInteractorStyle(nullptr);
    }
    if (window_)
        window_->RemoveObserver(callback_);
    style_ = nullptr;
    interactor_ = nullptr;
    renderer_ = nullptr;
    window_ = nullptr;
    callback_ = nullptr;
    doneCurrent();
}

vtkRenderer* VtkViewWidget::renderer() const { return renderer_; }
vtkGenericOpenGLRenderWindow* VtkViewWidget::renderWindow() const { return window_; }
vtkGenericRenderWindowInteractor* VtkViewWidget::interactor() const { return interactor_; }

void VtkViewWidget::makeCurrent()
{
    if (gl_->context())
        gl_->makeCurrent();
}

void VtkViewWidget::doneCurrent()
{
    if (gl_->context())
        gl_->doneCurrent();
}

void VtkViewWidget::update()
{
    gl_->update();
}

QImage VtkViewWidget::grabFramebuffer()
{
    if (!gl_->isValid())
        return {};
    return gl_->grabFramebuffer().convertToFormat(QImage::Format_RGB32);
}

QImage VtkViewWidget::grabImage()
{
    if (!gl_->isValid())
        return {};
    gl_->makeCurrent(); // binds the window's framebuffer object
    paintGL();
    gl_->update();      // and show the same frame on screen
    return gl_->grabFramebuffer().convertToFormat(QImage::Format_RGB32);
}

QImage VtkViewWidget::grabWithViews(QWidget* window)
{
    QImage image = window->grab().toImage().convertToFormat(QImage::Format_RGB32);
    QPainter painter(&image);
    const qreal dpr = image.devicePixelRatio();
    for (VtkViewWidget* view : window->findChildren<VtkViewWidget*>()) {
        if (!view->isVisible())
            continue;
        const QImage gl = view->grabImage();
        if (gl.isNull())
            continue;
        const QPoint at = view->mapTo(window, QPoint(0, 0));
        painter.drawImage(QRectF(QPointF(at) , QSizeF(view->size())), gl);
    }
    Q_UNUSED(dpr);
    return image;
}

void VtkViewWidget::onVtkEvent(vtkObject* caller, unsigned long eventId, void* clientData,
                               void* callData)
{
    static_cast<VtkViewWidget*>(clientData)->handleVtkEvent(caller, eventId, callData);
}

void VtkViewWidget::handleVtkEvent(vtkObject*, unsigned long eventId, void* callData)
{
    switch (eventId) {
    case vtkCommand::WindowMakeCurrentEvent:
        // Only when needed: rebinding the current context resets Qt's framebuffer behind
        // VTK's state cache (garbage stripes).
        if (gl_->context() && QOpenGLContext::currentContext() != gl_->context())
            gl_->makeCurrent();
        break;
    case vtkCommand::WindowIsCurrentEvent:
        if (callData)
            *static_cast<bool*>(callData) =
                gl_->context() && QOpenGLContext::currentContext() == gl_->context();
        break;
    case vtkCommand::WindowFrameEvent:
        break; // NoBlit: paintGL blits into Qt's framebuffer itself
    case vtkCommand::RenderEvent:
        update();
        break;
    case vtkCommand::ExitEvent:
        break;
    default:
        break;
    }
}

void VtkViewWidget::initializeGL()
{
    // A new context (first show, or re-parenting into another top-level window).
    window_->SetOwnContext(false);
    window_->OpenGLInitContext();
    window_->SetMapped(1);
    updateSize();
    initialized_ = true;
    connect(gl_->context(), &QOpenGLContext::aboutToBeDestroyed, this, [this] {
        makeCurrent();
        releaseGraphics();
        doneCurrent();
    });
}

void VtkViewWidget::releaseGraphics()
{
    if (!initialized_ || !window_)
        return;
    window_->ReleaseGraphicsResources(window_);
    initialized_ = false;
}

void VtkViewWidget::updateSize()
{
    const qreal dpr = devicePixelRatioF();
    const int w = std::max(1, int(std::lround(width() * dpr)));
    const int h = std::max(1, int(std::lround(height() * dpr)));
    interactor_->UpdateSize(w, h);
    const int* size = window_->GetSize();
    if (size[0] != w || size[1] != h)
        window_->SetSize(w, h);
}

void VtkViewWidget::resizeGL(int, int)
{
    updateSize();
}

void VtkViewWidget::paintGL()
{
    if (!window_ || !initialized_)
        return;
    updateSize();
    const int* size = window_->GetSize();
    const int w = size[0], h = size[1];

    vtkOpenGLState* state = window_->GetState();
    state->Reset(); // record what Qt left bound (its FBO, viewport...)
    state->Push();
    state->vtkglDepthFunc(GL_LEQUAL);

    QElapsedTimer timer;
    timer.start();
    window_->SetReadyForRendering(true);
    window_->Render();
    window_->SetReadyForRendering(false);
    lastRenderMs_ = timer.nsecsElapsed() * 1e-6;
    ++renderCount_;

    // VTK rendered into its own framebuffers: copy its display buffer into Qt's.
    state->PushFramebufferBindings();
    state->vtkglBindFramebuffer(GL_DRAW_FRAMEBUFFER, gl_->defaultFramebufferObject());
    state->vtkglDisable(GL_SCISSOR_TEST);
    state->vtkglViewport(0, 0, w, h);
    window_->BlitDisplayFramebuffer(0, 0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    // VTK leaves the background at alpha 0; the widget must be opaque.
    state->vtkglColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
    state->vtkglClearColor(0.f, 0.f, 0.f, 1.f);
    state->vtkglClear(GL_COLOR_BUFFER_BIT);
    state->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    state->PopFramebufferBindings();
    state->Pop();

    Q_EMIT rendered(lastRenderMs_);
}

void VtkViewWidget::setEventPosition(const QPointF& pos, Qt::KeyboardModifiers mods, int repeat)
{
    const qreal dpr = devicePixelRatioF();
    interactor_->SetEventInformationFlipY(int(std::lround(pos.x() * dpr)),
                                          int(std::lround(pos.y() * dpr)),
                                          (mods & Qt::ControlModifier) ? 1 : 0,
                                          (mods & Qt::ShiftModifier) ? 1 : 0, 0, repeat);
    interactor_->SetAltKey((mods & Qt::AltModifier) ? 1 : 0);
}

namespace {
unsigned long pressEventFor(Qt::MouseButton b)
{
    switch (b) {
    case Qt::LeftButton: return vtkCommand::LeftButtonPressEvent;
    case Qt::MiddleButton: return vtkCommand::MiddleButtonPressEvent;
    case Qt::RightButton: return vtkCommand::RightButtonPressEvent;
    default: return vtkCommand::NoEvent;
    }
}
unsigned long releaseEventFor(Qt::MouseButton b)
{
    switch (b) {
    case Qt::LeftButton: return vtkCommand::LeftButtonReleaseEvent;
    case Qt::MiddleButton: return vtkCommand::MiddleButtonReleaseEvent;
    case Qt::RightButton: return vtkCommand::RightButtonReleaseEvent;
    default: return vtkCommand::NoEvent;
    }
}
} // namespace

void VtkViewWidget::mousePressEvent(QMouseEvent* event)
{
    const unsigned long id = pressEventFor(event->button());
    if (id == vtkCommand::NoEvent)
        return QWidget::mousePressEvent(event);
    setEventPosition(event->position(), event->modifiers());
    interactor_->InvokeEvent(id, event);
    event->accept();
}

void VtkViewWidget::mouseDoubleClickEvent(QMouseEvent* event)
{
    const unsigned long id = pressEventFor(event->button());
    if (id == vtkCommand::NoEvent)
        return QWidget::mouseDoubleClickEvent(event);
    setEventPosition(event->position(), event->modifiers(), 1);
    interactor_->InvokeEvent(id, event);
    event->accept();
}

void VtkViewWidget::mouseReleaseEvent(QMouseEvent* event)
{
    const unsigned long id = releaseEventFor(event->button());
    if (id == vtkCommand::NoEvent)
        return QWidget::mouseReleaseEvent(event);
    setEventPosition(event->position(), event->modifiers());
    interactor_->InvokeEvent(id, event);
    event->accept();
}

void VtkViewWidget::mouseMoveEvent(QMouseEvent* event)
{
    setEventPosition(event->position(), event->modifiers());
    interactor_->InvokeEvent(vtkCommand::MouseMoveEvent, event);
    event->accept();
}

void VtkViewWidget::wheelEvent(QWheelEvent* event)
{
    const QPoint delta = event->angleDelta();
    setEventPosition(event->position(), event->modifiers());
    if (delta.y() > 0)
        interactor_->InvokeEvent(vtkCommand::MouseWheelForwardEvent, event);
    else if (delta.y() < 0)
        interactor_->InvokeEvent(vtkCommand::MouseWheelBackwardEvent, event);
    else if (delta.x() > 0)
        interactor_->InvokeEvent(vtkCommand::MouseWheelLeftEvent, event);
    else if (delta.x() < 0)
        interactor_->InvokeEvent(vtkCommand::MouseWheelRightEvent, event);
    event->accept();
}

namespace {
/// Fills the interactor's key information from a Qt key event; returns the ASCII code (0 for
/// keys without one).
char setKeyInformation(vtkRenderWindowInteractor* rwi, const QKeyEvent* event)
{
    const QString text = event->text();
    const char ascii = (text.size() == 1 && text[0].unicode() > 31 && text[0].unicode() < 127)
                           ? char(text[0].unicode())
                           : 0;
    const char* sym = keySymbol(event->key());
    const char asciiSym[2] = {ascii, 0};
    const Qt::KeyboardModifiers mods = event->modifiers();
    rwi->SetKeyEventInformation((mods & Qt::ControlModifier) ? 1 : 0,
                                (mods & Qt::ShiftModifier) ? 1 : 0, ascii,
                                event->isAutoRepeat() ? 1 : 0,
                                sym ? sym : (ascii ? asciiSym : nullptr));
    rwi->SetAltKey((mods & Qt::AltModifier) ? 1 : 0);
    return ascii;
}
} // namespace

void VtkViewWidget::keyPressEvent(QKeyEvent* event)
{
    const char ascii = setKeyInformation(interactor_, event);
    interactor_->InvokeEvent(vtkCommand::KeyPressEvent, event);
    if (ascii)
        interactor_->InvokeEvent(vtkCommand::CharEvent, event);
    event->accept();
}

void VtkViewWidget::keyReleaseEvent(QKeyEvent* event)
{
    setKeyInformation(interactor_, event);
    interactor_->InvokeEvent(vtkCommand::KeyReleaseEvent, event);
    event->accept();
}

void VtkViewWidget::enterEvent(QEnterEvent* event)
{
    setEventPosition(event->position(), event->modifiers());
    interactor_->InvokeEvent(vtkCommand::EnterEvent, event);
    QWidget::enterEvent(event);
}

void VtkViewWidget::leaveEvent(QEvent* event)
{
    interactor_->InvokeEvent(vtkCommand::LeaveEvent, event);
    QWidget::leaveEvent(event);
}

} // namespace tofmpi::gui
