// Writing outputs whole, below every layer that writes them: a directory or a file is written
// under a hidden name beside its place that ends in the writing process's id, then renamed into
// place once complete, so that a reader never finds it half-written and a failure leaves the last
// one as it was. What a process that is gone (killed) left under such a name is cleared by the
// next writer (LeftByAGoneProcess); a live one's is another writer's, at work.
#pragma once

#include <filesystem>
#include <functional>
#include <ostream>
#include <string>

namespace sim {

// .<name>.tmp-<pid> beside `target`: where this process stages it
std::filesystem::path StagingPath(const std::filesystem::path& target);
// true for a staged or retired name (.tmp-<pid>, .old-<pid>) whose process is gone
bool LeftByAGoneProcess(const std::string& name);

// Creates `dir` and the directories above it ("<dir>: cannot create the output directory: ...").
void CreateOutputDirectory(const std::filesystem::path& dir);

// Creates `final_dir`'s staging directory (and the directories above it) and returns its path.
std::string BeginAtomicDirectory(const std::string& final_dir);
// Replaces `final_dir` by the staged directory (a previous one there is removed).
void CommitAtomicDirectory(const std::string& staging_dir, const std::string& final_dir);
// Removes a staging directory after a failure.
void AbandonAtomicDirectory(const std::string& staging_dir);

// Writes a file through a temporary name and a rename.
void WriteFileAtomic(const std::string& path, const std::string& contents);
// The same, the contents streamed by `write`.
void WriteFileAtomic(const std::string& path, const std::function<void(std::ostream&)>& write);

}  // namespace sim
