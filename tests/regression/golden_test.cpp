// The six cases' outputs, and two with a human hand, against digests of what a known version
// wrote: a change that is meant to leave every figure alone (a refactoring, an optimization) must
// leave these digests alone too.
//
// Each case runs as a user runs it (repetition 1: jittered pushes, seeded noise); the digest is
// FNV-1a (64 bits, sim/files/digest.h) of timeseries.csv's bytes and of summary.json without its
// timing and path fields. A change that is meant to change a figure updates the table below, and
// says why in its commit: GOLDEN_PRINT=1 prints the new table.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cinttypes>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "sim/experiment/run_summary.h"
#include "sim/files/digest.h"
#include "support/process.h"
#include "support/source_paths.h"

namespace golden_test {

using sim::kTimingKeys;

namespace fs = std::filesystem;
using testing_support::Shell;
using testing_support::Slurp;

using sim::Fnv1a64;

struct Golden {
  const char* file;
  const char* case_name;
  uint64_t timeseries, summary;
};

// Written by the testbed after the layering into sim/plant, sim/experiment, sim/render, sim/app
// (which left every output identical), then changed on purpose by two fixes: the simulated tip
// p_true read at the state reached, not one physics step late (every case), and the Maxwell law
// integrating tau_ext only, not the joint-limit spring (case VI, whose wag brings joints into the
// spring's band); and by two columns more in the time series, the law's state (law_dq, law_int).
// The realistic robot interface (its settings default to the ideal robot) left the time series
// identical; summary.json gained figures: law_final_displacement_rad, the estimate's range in the
// pushes, the response delay, the displacements' directions against the torques, and the hands'
// and the board's contact figures (0 without them), and the tracking verdict ("ok"). The faster
// controller step (sigma_min in closed form and J* by Cholesky, the momentum from the pass of
// C^T qd, rotations about coordinate axes, the projector by rank-one updates) changed values at
// rounding only: compared file by file with the version before, at most 0.15 % of the time
// series' values differ, by about one unit in the last place of their single precision, and
// every figure of summary.json agrees to 5e-11 (relative). The links fixed to another folded
// into its body (scene.h: 12 links, 7 bodies; the same rigid bodies, the last link's inertia the
// sum of the tool's) changed values at rounding only: case I's time series is the same bytes, the
// others' differ in at most 0.17 % of their values, by about one unit in the last place of their
// single precision (most of them joint 3's torques of the pushes, zero but for rounding), and
// every figure of summary.json agrees to 5e-11 (relative, those above 1e-10); the hands' scenes
// keep every link a body. The drives' torques applied as the joints' forces, not through MuJoCo's
// motors (their sum with the friction in another order), changed values at rounding only: with
// the folding, case I's time series is still the same bytes, the others' differ in at most 0.17 %
// of their values (the hands' and the board's 0.001 %), every figure within 6e-11. The pushes'
// figures of a run where no push gave them became null instead of 0 (cases I and II, the hands),
// and each push records whether it ended before the run did ("ended"): the time series and
// every other figure the same. Likewise the hands' figures of a run without hands and the board's
// of one without its contact became null (all eight runs but the hands' contact figures): the
// time series and every other figure the same.
constexpr Golden kGolden[] = {
    {"case_1.yaml", "I", 0x5771cca160a15b28ULL, 0x4e8f6ddff2dd4f58ULL},
    {"case_2.yaml", "II", 0x8c0058c62a535d01ULL, 0x1838fb0d006e1b1fULL},
    {"case_3.yaml", "III", 0xfd95d99b7b7941b1ULL, 0xc5a4c1e84099d0abULL},
    {"case_4.yaml", "IV", 0xd884683bb8769d6dULL, 0xd74f45b25da00eb1ULL},
    {"case_5.yaml", "V", 0x5637ea2f9a44bb53ULL, 0x4f123fe3f3eb5adcULL},
    {"case_6.yaml", "VI", 0x6c13d60111990546ULL, 0x0bd91762cde84a66ULL},
    // the hands (mocap bodies in MuJoCo's contacts): added with the period's closing mj_step1
    // (which the next physics step then skips unless a hand moves), which left them identical
    {"human/press_maxwell.yaml", "press_maxwell", 0x0b7e3329df9dcacfULL, 0x4ae46bd2d954bb6dULL},
    // (its summary: contact_hold_end_force_max_n null, not 0 N, since an impact holds nothing;
    // and its contact's record without the hold's keys, which were 0: the rest the same)
    {"human/impact_voigt.yaml", "impact_voigt", 0x5dcd8bfe21f39916ULL, 0x945507e6e595f4e5ULL},
};

TEST(Golden, TheSixCasesAndTheHandsWriteTheSameTimeSeriesAndFigures) {
  const fs::path out = testing_support::TempPath("golden");
  fs::remove_all(out);
  const bool print = std::getenv("GOLDEN_PRINT") != nullptr;
  for (const Golden& g : kGolden) {
    const std::string cmd = std::string(testing_support::kTestbedBinary) + " run " +
                            testing_support::kSourceDir + "/scenarios/" + g.file +
                            " --rep 1 --quiet --out " + out.string();
    const auto o = Shell(cmd);
    ASSERT_EQ(o.code, 0) << cmd << "\n" << o.output;
    const fs::path run = out / (std::string("case_") + g.case_name) / "rep_01";
    const uint64_t timeseries = Fnv1a64(Slurp(run / "timeseries.csv"));
    nlohmann::json summary = nlohmann::json::parse(Slurp(run / "summary.json"));
    for (const std::string& key : kTimingKeys) summary.erase(key);
    summary.erase("scenario");
    summary.erase("testbed_build");  // (which build ran it: each commit's own)
    const uint64_t figures = Fnv1a64(summary.dump());
    if (print) {
      std::printf("    {\"%s\", \"%s\", 0x%016" PRIx64 "ULL, 0x%016" PRIx64 "ULL},\n", g.file,
                  g.case_name, timeseries, figures);
    }
    EXPECT_EQ(timeseries, g.timeseries) << g.file << ": timeseries.csv differs";
    EXPECT_EQ(figures, g.summary) << g.file << ": summary.json differs (timing aside)";
  }
  fs::remove_all(out);
}

}  // namespace golden_test
