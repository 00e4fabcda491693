#pragma once
// Safe file helpers: atomic writes (temporary file in the same folder, then
// rename) so a crash never leaves a half-written file, and JSON reading with
// errors that name the file and the position of the problem.
#include <nlohmann/json_fwd.hpp>
#include <string>

namespace gw {

/// Writes `content` to `path` atomically and durably: a temporary file in the
/// same folder is written and fsync'ed, renamed over `path`, then the folder is
/// fsync'ed. A kill or a power cut at any moment leaves either the complete old
/// file or the complete new one (a killed writer may leave a stray
/// "<name>.tmp<N>" beside it). A replaced file keeps its permissions, unless `mode` is
/// given (e.g. 0600 for a private key): then the temporary file is created with exactly
/// that mode before any byte is written, so the content is never readable by others.
/// Throws InputError naming the file on failure (the temporary file is removed).
void writeFileAtomic(const std::string& path, const std::string& content, int mode = -1);

/// Reads a whole file; InputError if missing or unreadable.
std::string readTextFile(const std::string& path);

/// Parses a JSON file; InputError with the parser's message on malformed JSON.
nlohmann::json readJsonFile(const std::string& path);

}  // namespace gw
