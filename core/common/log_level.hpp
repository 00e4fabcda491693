#pragma once
// Severity of a message for the user (the workbench log and status bar).

namespace gw {

enum class LogLevel { Info = 0, Warning = 1, Error = 2 };

}  // namespace gw
