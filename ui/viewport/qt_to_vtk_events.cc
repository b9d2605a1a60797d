#include "ui/viewport/qt_to_vtk_events.h"

#include <string>

#include <QEnterEvent>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QWheelEvent>
#include <QtMath>

#include <vtkCommand.h>
#include <vtkRenderWindowInteractor.h>

namespace colorscan::ui {
namespace {

constexpr int kWheelNotch = 120;  // Qt's angle delta of one mouse-wheel notch

// Sets the modifier keys and the position (Qt logical pixels, origin top left) of the next
// VTK event. `repeat_count` 1 marks a double click.
void SetPointerInfo(vtkRenderWindowInteractor& interactor, QPointF position,
                    Qt::KeyboardModifiers modifiers, double device_pixel_ratio,
                    int repeat_count = 0) {
  interactor.SetAltKey(modifiers.testFlag(Qt::AltModifier) ? 1 : 0);
  interactor.SetEventInformationFlipY(qRound(position.x() * device_pixel_ratio),
                                      qRound(position.y() * device_pixel_ratio),
                                      modifiers.testFlag(Qt::ControlModifier) ? 1 : 0,
                                      modifiers.testFlag(Qt::ShiftModifier) ? 1 : 0,
                                      /*keycode=*/0, repeat_count, /*keysym=*/nullptr);
}

unsigned long ButtonEvent(Qt::MouseButton button, bool pressed) {
  switch (button) {
    case Qt::LeftButton:
      return pressed ? vtkCommand::LeftButtonPressEvent : vtkCommand::LeftButtonReleaseEvent;
    case Qt::MiddleButton:
      return pressed ? vtkCommand::MiddleButtonPressEvent : vtkCommand::MiddleButtonReleaseEvent;
    case Qt::RightButton:
      return pressed ? vtkCommand::RightButtonPressEvent : vtkCommand::RightButtonReleaseEvent;
    default:
      return vtkCommand::NoEvent;
  }
}

void ForwardMouse(const QMouseEvent& event, double device_pixel_ratio,
                  vtkRenderWindowInteractor& interactor) {
  // VTK has no double-click event: it is a second press with a repeat count of 1.
  const bool double_click = event.type() == QEvent::MouseButtonDblClick;
  SetPointerInfo(interactor, event.position(), event.modifiers(), device_pixel_ratio,
                 double_click ? 1 : 0);
  unsigned long vtk_event = vtkCommand::MouseMoveEvent;
  if (event.type() != QEvent::MouseMove) {
    const bool pressed = event.type() != QEvent::MouseButtonRelease;
    vtk_event = ButtonEvent(event.button(), pressed);
  }
  if (vtk_event != vtkCommand::NoEvent) interactor.InvokeEvent(vtk_event);
}

// X11 key names, which is what VTK's styles compare KeySym against ("Left", "Return", ...).
std::string KeySym(int qt_key, char ascii) {
  switch (qt_key) {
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
    default: break;
  }
  if (qt_key >= Qt::Key_F1 && qt_key <= Qt::Key_F12) {
    return "F" + std::to_string(qt_key - Qt::Key_F1 + 1);
  }
  if (ascii > ' ') return std::string(1, ascii);
  return "None";
}

void ForwardKey(const QKeyEvent& event, vtkRenderWindowInteractor& interactor) {
  const QString text = event.text();
  const char ascii =
      (text.size() == 1 && text[0].unicode() < 128) ? static_cast<char>(text[0].unicode()) : 0;
  const Qt::KeyboardModifiers modifiers = event.modifiers();
  interactor.SetAltKey(modifiers.testFlag(Qt::AltModifier) ? 1 : 0);
  interactor.SetKeyEventInformation(modifiers.testFlag(Qt::ControlModifier) ? 1 : 0,
                                    modifiers.testFlag(Qt::ShiftModifier) ? 1 : 0, ascii,
                                    event.isAutoRepeat() ? 1 : 0,
                                    KeySym(event.key(), ascii).c_str());
  const bool pressed = event.type() == QEvent::KeyPress;
  interactor.InvokeEvent(pressed ? vtkCommand::KeyPressEvent : vtkCommand::KeyReleaseEvent);
  // VTK's styles act on characters ('r' resets the camera, 'w' wireframe, ...).
  if (pressed && ascii != 0) interactor.InvokeEvent(vtkCommand::CharEvent);
}

}  // namespace

bool QtToVtkEvents::Forward(const QEvent& event, double device_pixel_ratio,
                            vtkRenderWindowInteractor& interactor) {
  switch (event.type()) {
    case QEvent::MouseButtonPress:
    case QEvent::MouseButtonDblClick:
    case QEvent::MouseButtonRelease:
    case QEvent::MouseMove:
      ForwardMouse(static_cast<const QMouseEvent&>(event), device_pixel_ratio, interactor);
      return true;
    case QEvent::Wheel:
      ForwardWheel(static_cast<const QWheelEvent&>(event), device_pixel_ratio, interactor);
      return true;
    case QEvent::KeyPress:
    case QEvent::KeyRelease:
      ForwardKey(static_cast<const QKeyEvent&>(event), interactor);
      return true;
    case QEvent::Enter: {
      const auto& enter = static_cast<const QEnterEvent&>(event);
      SetPointerInfo(interactor, enter.position(), enter.modifiers(), device_pixel_ratio);
      interactor.InvokeEvent(vtkCommand::EnterEvent);
      return true;
    }
    case QEvent::Leave:
      interactor.InvokeEvent(vtkCommand::LeaveEvent);
      return true;
    default:
      return false;
  }
}

void QtToVtkEvents::ForwardWheel(const QWheelEvent& wheel, double device_pixel_ratio,
                                 vtkRenderWindowInteractor& interactor) {
  SetPointerInfo(interactor, wheel.position(), wheel.modifiers(), device_pixel_ratio);
  wheel_remainder_ += wheel.angleDelta().y();
  for (; wheel_remainder_ >= kWheelNotch; wheel_remainder_ -= kWheelNotch) {
    interactor.InvokeEvent(vtkCommand::MouseWheelForwardEvent);
  }
  for (; wheel_remainder_ <= -kWheelNotch; wheel_remainder_ += kWheelNotch) {
    interactor.InvokeEvent(vtkCommand::MouseWheelBackwardEvent);
  }
}

}  // namespace colorscan::ui
