// Writing results so that nothing is half-written: a run's files go to a temporary directory
// beside their destination, which is renamed into place once everything is on disk.
#pragma once

#include <nlohmann/json.hpp>
#include <functional>
#include <ostream>
#include <string>

namespace sim {

// Creates `final_dir`'s staging directory and returns its path.
std::string BeginAtomicDirectory(const std::string& final_dir);
// Replaces `final_dir` by the staged directory (a previous result there is removed).
void CommitAtomicDirectory(const std::string& staging_dir, const std::string& final_dir);
// Removes a staging directory after a failure.
void AbandonAtomicDirectory(const std::string& staging_dir);

// Writes a file through a temporary name and a rename.
void WriteFileAtomic(const std::string& path, const std::string& contents);
// The same, the contents streamed by `write`.
void WriteFileAtomic(const std::string& path, const std::function<void(std::ostream&)>& write);

// Shortest text that reads back to the same double.
void AppendNumber(std::string& out, double v);

nlohmann::json ReadJson(const std::string& path);

}  // namespace sim
