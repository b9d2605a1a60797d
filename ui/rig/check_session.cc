#include "ui/rig/check_session.h"

#include <optional>

#include "core/common/errors.h"
#include "hardware/rig.h"
#include "hardware/sim/sim_world.h"
#include "ui/rig/rig_controller.h"

namespace colorscan::ui {

// Forwards the check's progress to the page and turns Cancel() into a cancel request.
class CheckSession::CheckProgress final : public core::Progress {
 public:
  explicit CheckProgress(CheckSession* session) : session_(session) {}
  void Report(const std::string& stage, std::size_t done, std::size_t total) override {
    if (session_->cancel_requested_) RequestCancel();
    emit session_->progress(QString::fromStdString(stage), done, total);
  }

 private:
  CheckSession* session_;
};

CheckSession::CheckSession(RigController* controller, QObject* parent) : QObject(parent), controller_(controller) {
  qRegisterMetaType<SharedCheckReport>();
}

namespace {

// The simulated rig of the open one with the artifact as its object (sim or sim:ideal).
std::string SimRigWithArtifact(const hw::Rig& open, const std::string& artifact) {
  return std::string(open.simulation->rig().name == "sim-ideal" ? "sim:ideal:" : "sim:") + artifact;
}

}  // namespace

void CheckSession::Run(const QString& artifact_name, int positions, int step_stride) {
  cancel_requested_ = false;
  try {
    hw::Rig* open = controller_->rig_in_thread();
    if (open == nullptr) throw core::InputError("no rig is open");
    const std::string artifact_spec = artifact_name.toStdString();
    const core::CheckArtifact artifact = core::CheckArtifactByName(artifact_spec);
    std::optional<hw::Rig> simulated;
    hw::Rig* rig = open;
    if (open->simulation && open->simulation->rig().object != artifact_spec) {
      simulated.emplace(hw::OpenRig(SimRigWithArtifact(*open, artifact_spec)));
      rig = &*simulated;
    }
    // A real rig's positioner asks the operator on the terminal between positions, which
    // the GUI cannot answer: there the check measures the artifact where it stands.
    if (!rig->simulation && positions > 1)
      throw core::InputError("on a real rig the check here measures one position at a time: set Positions to 1, "
                             "move the artifact between checks (or use colorscan-cli check, which asks)");
    app::ArtifactCheckOptions options;
    options.positions = positions;
    options.frame.step_stride = step_stride;
    CheckProgress progress(this);
    auto report = std::make_shared<app::ArtifactCheckReport>(
        app::RunArtifactCheck(*rig, controller_->calibration(), artifact, options, progress));
    emit checkFinished(report, QString::fromStdString(app::CheckReportText(*report)));
  } catch (const std::exception& e) {
    emit failed(QString::fromStdString(e.what()));
  }
}

}  // namespace colorscan::ui
