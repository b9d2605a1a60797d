#pragma once
// Waiting on a condition in GUI tests (never a fixed delay): runs the event loop until
// `done()` holds or `timeout_ms` has passed, and returns done().

#include <QApplication>
#include <QElapsedTimer>

namespace colorscan::ui::test {

template <typename F>
bool WaitFor(F done, int timeout_ms) {
  QElapsedTimer timer;
  timer.start();
  while (!done() && timer.elapsed() < timeout_ms) QApplication::processEvents(QEventLoop::AllEvents, 20);
  return done();
}

}  // namespace colorscan::ui::test
