#pragma once
// Safe file helpers: atomic writes (temporary file in the same folder, then
// rename) so a crash never leaves a half-written file, and JSON reading with
// errors that name the file and the position of the problem.
#include <nlohmann/json_fwd.hpp>
#include <string>

namespace gw {

/// Writes `content` to `path` atomically. Throws InputError naming the file on failure.
void writeFileAtomic(const std::string& path, const std::string& content);

/// Reads a whole file; InputError if missing or unreadable.
std::string readTextFile(const std::string& path);

/// Parses a JSON file; InputError with the parser's message on malformed JSON.
nlohmann::json readJsonFile(const std::string& path);

}  // namespace gw
