// The README's quick commands run as written: each line of the block under "Using the testbed",
// from the repository's root, with this build's testbed for `build/testbed` and a private folder
// for `/tmp/` (so that two suites at once do not meet); the rendered run is left out (a minute of
// frames; the render tests cover it).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <sstream>

#include "support/process.h"
#include "support/source_paths.h"

namespace readme_test {

namespace fs = std::filesystem;
using testing_support::Shell;
using testing_support::Slurp;

const std::string kSource = testing_support::kSourceDir;

std::vector<std::string> QuickCommands() {
  const std::string readme = Slurp(fs::path(kSource) / "README.md");
  const size_t marker = readme.find("<!-- quick commands:");
  const size_t begin = readme.find("```sh\n", marker);
  const size_t end = readme.find("```\n", begin + 6);
  if (marker == std::string::npos || begin == std::string::npos || end == std::string::npos)
    return {};
  std::vector<std::string> out;
  std::istringstream block(readme.substr(begin + 6, end - begin - 6));
  for (std::string line; std::getline(block, line);) {
    const size_t comment = line.find("  #");
    if (comment != std::string::npos) line = line.substr(0, comment);
    while (!line.empty() && line.back() == ' ') line.pop_back();
    if (!line.empty()) out.push_back(line);
  }
  return out;
}

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  for (size_t at = 0; (at = text.find(from, at)) != std::string::npos; at += to.size())
    text.replace(at, from.size(), to);
  return text;
}

TEST(Readme, ItsQuickCommandsRunAsWritten) {
  const std::vector<std::string> commands = QuickCommands();
  ASSERT_GE(commands.size(), 10u) << "README.md: no quick commands block found";
  const fs::path tmp = testing_support::TempPath("readme");
  fs::remove_all(tmp);
  fs::create_directories(tmp);
  int ran = 0;
  for (const std::string& written : commands) {
    ASSERT_EQ(written.rfind("build/testbed ", 0), 0u) << written;
    if (written.find("--render") != std::string::npos) continue;
    // /tmp/ first: the binary's own path may lie under /tmp
    const std::string command =
        Replace(Replace(written, "/tmp/", tmp.string() + "/"), "build/testbed ",
                std::string(testing_support::kTestbedBinary) + " ");
    const auto o = Shell("cd '" + kSource + "' && " + command + " > /dev/null");
    EXPECT_EQ(o.code, 0) << written << "\n" << o.output;
    ++ran;
  }
  EXPECT_GE(ran, 10);
  // what the comments promise
  EXPECT_TRUE(fs::exists(tmp / "r/case_IV/rep_03/summary.json"));
  EXPECT_TRUE(fs::exists(tmp / "six/report.md"));
  EXPECT_TRUE(fs::exists(tmp / "six/figures/whiteboard_cases.png"));
  EXPECT_TRUE(fs::exists(tmp / "scene.xml"));
  EXPECT_TRUE(fs::exists(tmp / "iiwa7/summary.csv"));
  fs::remove_all(tmp);
}

// The Slurm recipe sizes its array from the emitted job list, whatever the batch: no fixed count
TEST(Readme, TheSlurmRecipeSizesItsArrayFromTheJobList) {
  const std::string readme = Slurp(fs::path(kSource) / "README.md");
  const size_t at = readme.find("# Slurm: one array task per line");
  ASSERT_NE(at, std::string::npos);
  const std::string recipe = readme.substr(at, readme.find("```", at) - at);
  EXPECT_NE(recipe.find("--array=1-\"$(wc -l < jobs.txt)\""), std::string::npos) << recipe;
  EXPECT_EQ(recipe.find("--array=1-6"), std::string::npos) << recipe;  // 1-60, a fixed batch
  EXPECT_NE(recipe.find("${SLURM_ARRAY_TASK_ID}p"), std::string::npos) << recipe;
}

}  // namespace readme_test
