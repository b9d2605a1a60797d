#pragma once
// The calibration check (app/calibration/artifact_check.h) run in the rig thread for the
// GUI's check wizard: the page only asks and shows; the scans and fits run here, in the
// RigController's thread, and the report comes back as a queued signal. Cancel() is the only
// direct (thread-safe) call.
//
// On a simulated rig the session stands in for the engineer's hands: unless the open rig
// already scans an artifact, it sets up the same simulated rig (sim or sim:ideal) with the
// artifact in place of the object, for the check only. The calibration checked is always the
// one the open rig's scans use.

#include <atomic>
#include <memory>

#include <QMetaType>
#include <QObject>
#include <QString>

#include "app/calibration/artifact_check.h"

namespace colorscan::ui {

class RigController;

using SharedCheckReport = std::shared_ptr<const app::ArtifactCheckReport>;

class CheckSession : public QObject {
  Q_OBJECT

 public:
  // `controller` must live in the thread this session is moved to.
  explicit CheckSession(RigController* controller, QObject* parent = nullptr);

  // Thread-safe: stops a running check at its next laser step (laser off).
  void Cancel() { cancel_requested_ = true; }

 public slots:
  // Scans `artifact` ("sphere-bar" or "flat-plate") in `positions` positions with every
  // `step_stride`th laser step; checkFinished() or failed() ends it.
  void Run(const QString& artifact, int positions, int step_stride);

 signals:
  void progress(const QString& stage, qulonglong done, qulonglong total);
  void checkFinished(const colorscan::ui::SharedCheckReport& report, const QString& text);
  void failed(const QString& message);

 private:
  class CheckProgress;

  RigController* controller_;
  std::atomic<bool> cancel_requested_{false};
};

}  // namespace colorscan::ui

Q_DECLARE_METATYPE(colorscan::ui::SharedCheckReport)
