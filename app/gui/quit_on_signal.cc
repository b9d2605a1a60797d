#include "app/gui/quit_on_signal.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <stdexcept>

#include <QSocketNotifier>

namespace colorscan::gui {
namespace {

constexpr int kSignals[] = {SIGTERM, SIGINT};
int g_write_end = -1;  // the pipe the handler writes into; one QuitOnSignal at a time

extern "C" void WriteSignalNumber(int signal_number) {
  const int saved_errno = errno;
  const unsigned char byte = static_cast<unsigned char>(signal_number);
  [[maybe_unused]] const ssize_t n = ::write(g_write_end, &byte, 1);  // non-blocking: a full pipe already wakes us
  errno = saved_errno;
}

}  // namespace

QuitOnSignal::QuitOnSignal(std::function<void(int)> on_signal, QObject* parent)
    : QObject(parent), on_signal_(std::move(on_signal)) {
  if (g_write_end >= 0) throw std::logic_error("QuitOnSignal: only one may exist at a time");
  if (::pipe2(pipe_, O_CLOEXEC | O_NONBLOCK) != 0) throw std::runtime_error("cannot create the signal pipe");
  g_write_end = pipe_[1];
  notifier_ = new QSocketNotifier(pipe_[0], QSocketNotifier::Read, this);
  connect(notifier_, &QSocketNotifier::activated, this, &QuitOnSignal::ReadSignal);
  struct sigaction action = {};
  action.sa_handler = WriteSignalNumber;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  for (int s : kSignals) sigaction(s, &action, nullptr);
}

QuitOnSignal::~QuitOnSignal() {
  for (int s : kSignals) std::signal(s, SIG_DFL);
  g_write_end = -1;
  delete notifier_;
  ::close(pipe_[0]);
  ::close(pipe_[1]);
}

void QuitOnSignal::ReadSignal() {
  unsigned char byte = 0;
  while (::read(pipe_[0], &byte, 1) == 1) on_signal_(byte);
}

}  // namespace colorscan::gui
