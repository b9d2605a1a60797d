#pragma once
// The session log a service engineer reads (docs/reliability.md, "Logs and support bundle"):
// one file per session of colorscan-cli or the GUI, with what the rig did (opened, laser on and
// off, steps, pictures, grab errors, frames saved) and every error, one timestamped UTC line
// each, flushed as written so a crash loses nothing. Until StartSessionLog() is called the
// functions below do nothing, so libraries and tests log freely without writing files.

#include <string>

namespace colorscan::core::log {

// $COLORSCAN_LOG_DIR, else $XDG_STATE_HOME/colorscan/logs, else ~/.local/state/colorscan/logs.
std::string DefaultLogDir();

// Opens DIR/PROGRAM-YYYYMMDD-HHMMSS-PID.log for this session and returns its path; the oldest
// session logs beyond the newest 100 in DIR are removed. Throws core::RuntimeError naming DIR
// when it cannot be written (the caller decides whether a session may run without a log).
std::string StartSessionLog(const std::string& program, const std::string& dir);

// From now on the session is also written to PROJECT/logs/, starting with the lines logged so
// far, so a project carries the log of every session that wrote into it; a later call for
// another project ends the earlier project's file (one project at a time). Returns the path, or
// "" when no session log was started. Throws core::RuntimeError when it cannot be written.
std::string AddProjectLog(const std::string& project_dir);

// The current session's file ("" when none).
std::string SessionLogPath();

void Debug(const std::string& message);  // every step and picture
void Info(const std::string& message);   // devices opened, laser on/off, frames saved
void Warn(const std::string& message);   // retried faults (a timeout the next grab fixed)
void Error(const std::string& message);  // every error that reached the operator

// Ends the session: flushes and closes the files (also done at exit).
void EndSessionLog();

}  // namespace colorscan::core::log
