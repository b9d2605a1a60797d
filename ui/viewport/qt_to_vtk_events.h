#pragma once
// Turns Qt input events into the events a VTK interactor understands (internal to ui/).
//
// VTK's interactor styles read the event's position in render-window pixels with the origin
// at the bottom left; Qt gives positions in device-independent pixels with the origin at the
// top left. So positions are multiplied by the device pixel ratio and Y is flipped (by the
// interactor, against its own size, which the viewport keeps in device pixels).

class QEvent;
class QWheelEvent;
class vtkRenderWindowInteractor;

namespace colorscan::ui {

class QtToVtkEvents {
 public:
  // Forwards `event` to `interactor` if it is a mouse, wheel, key, enter or leave event.
  // Returns whether it was forwarded. The Qt event is left for Qt to handle as well.
  bool Forward(const QEvent& event, double device_pixel_ratio,
               vtkRenderWindowInteractor& interactor);

 private:
  void ForwardWheel(const QWheelEvent& wheel, double device_pixel_ratio,
                    vtkRenderWindowInteractor& interactor);

  // Wheel rotation (in Qt's eighths of a degree) not yet turned into whole VTK wheel steps:
  // touchpads send many small deltas, VTK only knows steps of one notch (120).
  int wheel_remainder_ = 0;
};

}  // namespace colorscan::ui
