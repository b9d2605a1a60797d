#pragma once
// colorscan-cli's session log (core/log/session_log.h): opened in the standard log folder
// once the command line parsed, added to the project folder by the commands that write one.

namespace colorscan::app::cli {

// Starts the session log and writes the command line into it. A log folder that cannot be
// written is said on stderr; the command runs all the same.
void StartCliSessionLog(int argc, char** argv);

// Logs the exit code (and the error's message, when there is one); returns `code`.
int LogExit(int code, const char* error = nullptr);

}  // namespace colorscan::app::cli
