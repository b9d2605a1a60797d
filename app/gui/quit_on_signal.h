#pragma once
// SIGTERM and SIGINT end the workstation cleanly (docs/reliability.md, "Laser and motion
// safety"): the signal handler only writes the signal's number into a pipe (all a handler may
// safely do); a QSocketNotifier reads it in the GUI thread, which then closes the window. The
// window's end stops the rig thread: a scan is cancelled at its next step, the alignment mode
// ends, the laser goes off and the rig is closed before the process exits.

#include <functional>

#include <QObject>

class QSocketNotifier;

namespace colorscan::gui {

class QuitOnSignal final : public QObject {
 public:
  // Installs the handlers; `on_signal` runs in the GUI thread with the signal's number.
  explicit QuitOnSignal(std::function<void(int signal_number)> on_signal, QObject* parent = nullptr);
  ~QuitOnSignal() override;  // the default handlers again
  QuitOnSignal(const QuitOnSignal&) = delete;
  QuitOnSignal& operator=(const QuitOnSignal&) = delete;

 private:
  void ReadSignal();

  std::function<void(int)> on_signal_;
  int pipe_[2] = {-1, -1};
  QSocketNotifier* notifier_ = nullptr;
};

}  // namespace colorscan::gui
