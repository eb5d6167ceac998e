// The README's Slurm recipe, run for real: a one-node Slurm cluster of this machine
// (tests/slurm/cluster.sh: Debian's munged, slurmctld and slurmd on private ports, stopped after),
// an emitted job list submitted with the recipe as written (an array job, `sbatch --wait`), and the
// results found identical to the built-in runner's (timing fields aside).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "sim/experiment/run_summary.h"
#include "support/process.h"
#include "support/source_paths.h"

namespace slurm_test {

namespace fs = std::filesystem;
using testing_support::Shell;
using testing_support::Slurp;

const std::string kSource = testing_support::kSourceDir;
const std::string kTestbed = testing_support::kTestbedBinary;
const std::string kCluster = kSource + "/tests/slurm/cluster.sh";

// the README's recipe: from its first line to the end of its block
std::string SlurmRecipe() {
  const std::string readme = Slurp(fs::path(kSource) / "README.md");
  const size_t at = readme.find("# Slurm: one array task per line");
  if (at == std::string::npos) return "";
  return readme.substr(at, readme.find("```", at) - at);
}

TEST(Slurm, TheReadmesRecipeRunsAnEmittedJobListWithTheBuiltInRunnersResults) {
  const std::string recipe = SlurmRecipe();
  ASSERT_NE(recipe.find("sbatch --wait"), std::string::npos) << "README.md: " << recipe;
  const fs::path cluster = testing_support::TempPath("slurm");
  const fs::path work = testing_support::TempPath("slurm_work");
  const fs::path builtin = testing_support::TempPath("slurm_builtin");
  const fs::path external = testing_support::TempPath("slurm_results");
  for (const fs::path& p : {cluster, work, builtin, external}) fs::remove_all(p);
  fs::create_directories(work);

  const auto started = Shell(kCluster + " start " + cluster.string() + " </dev/null");
  struct Stop {
    fs::path dir;
    ~Stop() { Shell(kCluster + " stop " + dir.string()); }
  } stop{cluster};
  ASSERT_EQ(started.code, 0) << started.output;

  const std::string scenarios =
      kSource + "/scenarios/case_1.yaml " + kSource + "/scenarios/case_3.yaml";
  const std::string batch = kTestbed + " batch " + scenarios + " --reps 2 --jobs 2 --out ";
  const auto ran = Shell(batch + builtin.string());
  ASSERT_EQ(ran.code, 0) << ran.output;
  const auto emitted =
      Shell(batch + external.string() + " --emit-jobs " + (work / "jobs.txt").string());
  ASSERT_EQ(emitted.code, 0) << emitted.output;
  std::ofstream(work / "recipe.sh") << recipe;
  const auto submitted = Shell("cd '" + work.string() + "' && . '" + (cluster / "env").string() +
                               "' && bash recipe.sh </dev/null");
  ASSERT_EQ(submitted.code, 0) << submitted.output;
  EXPECT_NE(submitted.output.find("Submitted batch job"), std::string::npos) << submitted.output;
  ASSERT_EQ(Shell(kTestbed + " summary " + external.string()).code, 0);

  for (const char* run : {"case_I/rep_00", "case_I/rep_01", "case_III/rep_00", "case_III/rep_01"}) {
    ASSERT_TRUE(fs::exists(external / run / "summary.json")) << run << " did not run";
    EXPECT_EQ(Slurp(builtin / run / "timeseries.csv"), Slurp(external / run / "timeseries.csv"))
        << run;
    nlohmann::json a = testing_support::ReadJson((builtin / run / "summary.json").string());
    nlohmann::json b = testing_support::ReadJson((external / run / "summary.json").string());
    for (const std::string& timing : sim::kTimingKeys) a.erase(timing), b.erase(timing);
    EXPECT_EQ(a, b) << run;
  }
  EXPECT_TRUE(fs::exists(external / "summary.csv"));
}

}  // namespace slurm_test
