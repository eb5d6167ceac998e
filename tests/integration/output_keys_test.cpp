// The output files hold exactly the keys and columns their tables document (output_keys.h), and
// the README's generated sections are what the testbed prints today.
#include "sim/experiment/output_keys.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "sim/experiment/run_summary.h"
#include "sim/experiment/trace.h"
#include "support/process.h"
#include "support/source_paths.h"

namespace sim {
namespace output_keys_test {

namespace fs = std::filesystem;
using testing_support::Shell;
using testing_support::Slurp;

const std::string kSource = testing_support::kSourceDir;
const std::string kTestbed = testing_support::kTestbedBinary;

fs::path Fresh(const std::string& name) {
  const fs::path dir = testing_support::TempPath("keys_" + name);
  fs::remove_all(dir);
  return dir;
}

std::vector<std::string> CsvHeader(const fs::path& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> out;
  std::stringstream s(line);
  for (std::string cell; std::getline(s, cell, ',');) out.push_back(cell);
  return out;
}

std::set<std::string> KeysOf(const std::vector<KeyInfo>& table) {
  std::set<std::string> out;
  for (const KeyInfo& k : table) out.insert(k.key);
  return out;
}

// the columns of a summary or sweep table: "<figure>..." stands for each number of the runs;
// `swept`: a sweep's keys (none: not a sweep, no point column)
std::vector<std::string> Expected(const std::vector<KeyInfo>& table,
                                  const std::set<std::string>& numbers,
                                  const std::vector<std::string>& swept) {
  std::vector<std::string> out;
  for (const KeyInfo& k : table) {
    const std::string key = k.key;
    if (key.rfind("<figure>", 0) == 0) {
      if (key == "<figure>_mean") {
        for (const std::string& f : numbers) {
          for (const char* s : {"_mean", "_min", "_max"}) out.push_back(f + s);
        }
      } else if (key == "<figure>") {
        out.insert(out.end(), numbers.begin(), numbers.end());
      }
    } else if (key == "point") {
      if (!swept.empty()) out.push_back(key);
      out.insert(out.end(), swept.begin(), swept.end());
    } else {
      out.push_back(key);
    }
  }
  return out;
}

TEST(OutputKeys, EveryKeyAndColumnTheFilesHoldIsDocumentedAndEveryDocumentedOneIsWritten) {
  const fs::path out = Fresh("runs");
  // pushes with a compliance level (case IV) and a hand (press under Voigt): every record kind
  for (const std::string scenario : {"case_4.yaml", "human/press_voigt.yaml"}) {
    const auto o = Shell(kTestbed + " run " + kSource + "/scenarios/" + scenario +
                         " --quiet --set simulation.duration_s=6 --out " + out.string());
    ASSERT_EQ(o.code, 0) << o.output;
  }
  std::set<std::string> top, push, contact;
  for (const fs::path run : {out / "case_IV/rep_00", out / "case_press_voigt/rep_00"}) {
    const nlohmann::json j = nlohmann::json::parse(Slurp(run / "summary.json"));
    for (const auto& [key, value] : j.items()) top.insert(key);
    for (const nlohmann::json& p : j.value("pushes", nlohmann::json::array())) {
      for (const auto& [key, value] : p.items()) push.insert(key);
    }
    for (const nlohmann::json& c : j.value("contacts", nlohmann::json::array())) {
      for (const auto& [key, value] : c.items()) contact.insert(key);
    }
  }
  std::set<std::string> documented = KeysOf(kSummaryKeys);
  for (size_t i = 0; i < kFigureCount; ++i) documented.insert(kFigures[i].key);
  EXPECT_EQ(top, documented);
  EXPECT_EQ(push, KeysOf(kPushKeys));
  EXPECT_EQ(contact, KeysOf(kContactKeys));

  // timeseries.csv: case IV's two levels (the circle, Maxwell), with the push-free run's q_ref
  EXPECT_EQ(CsvHeader(out / "case_IV/rep_00/timeseries.csv"),
            ExpandColumns(kTimeseriesColumns, 7, 2));

  // summary.csv, and a sweep's two tables
  ASSERT_EQ(Shell(kTestbed + " summary " + out.string()).code, 0);
  // the tables' figures, in the order of their names: every figure, and the run's other numbers
  std::set<std::string> numbers;
  for (size_t i = 0; i < kFigureCount; ++i) numbers.insert(kFigures[i].key);
  for (const auto& [key, value] :
       ReadRunSummary((out / "case_IV/rep_00/summary.json").string()).Numbers()) {
    numbers.insert(key);
  }
  EXPECT_EQ(CsvHeader(out / "summary.csv"), Expected(kSummaryCsvColumns, numbers, {}));
  const fs::path sweep = Fresh("sweep");
  const auto o =
      Shell(kTestbed + " batch " + kSource + "/scenarios/case_1.yaml --reps 1 --out " +
            sweep.string() + " --set simulation.duration_s=0.5 --sweep tasks.0.gain_per_s=40,50");
  ASSERT_EQ(o.code, 0) << o.output;
  numbers.clear();
  for (size_t i = 0; i < kFigureCount; ++i) numbers.insert(kFigures[i].key);
  for (const auto& [key, value] :
       ReadRunSummary((sweep / "point_000/case_I/rep_00/summary.json").string()).Numbers()) {
    numbers.insert(key);
  }
  EXPECT_EQ(CsvHeader(sweep / "summary.csv"),
            Expected(kSummaryCsvColumns, numbers, {"tasks.0.gain_per_s"}));
  EXPECT_EQ(CsvHeader(sweep / "sweep.csv"),
            Expected(kSweepCsvColumns, numbers, {"tasks.0.gain_per_s"}));
  fs::remove_all(out);
  fs::remove_all(sweep);
}

// the text between "<!-- begin: NAME -->" and "<!-- end: NAME -->" in the README, fences
// stripped
std::string ReadmeBlock(const std::string& name) {
  const std::string readme = Slurp(fs::path(kSource) / "README.md");
  const std::string begin = "<!-- begin: " + name + " -->\n", end = "<!-- end: " + name + " -->";
  const size_t a = readme.find(begin), b = readme.find(end);
  if (a == std::string::npos || b == std::string::npos || b < a) return "(no block " + name + ")";
  std::string block = readme.substr(a + begin.size(), b - a - begin.size());
  if (block.rfind("```yaml\n", 0) == 0 && block.size() >= 12 &&
      block.compare(block.size() - 4, 4, "```\n") == 0) {
    block = block.substr(8, block.size() - 12);
  }
  return block;
}

// timeseries.npy (--timeseries-format npy): NumPy's format 1.0, the CSV's columns as float32
// fields with the CSV's values; numpy reads it; the report's readers and a resumed batch take it.
TEST(Timeseries, TheNpyFileHoldsTheCsvsColumnsAndValues) {
  const fs::path csv = Fresh("ts_csv"), npy = Fresh("ts_npy");
  const std::string batch =
      kTestbed + " batch " + kSource + "/scenarios/case_4.yaml --reps 1 --jobs 1 --out ";
  ASSERT_EQ(Shell(batch + csv.string()).code, 0);
  const auto ran = Shell(batch + npy.string() + " --timeseries-format npy");
  ASSERT_EQ(ran.code, 0) << ran.output;
  const fs::path run = "case_IV/rep_00";
  ASSERT_TRUE(fs::exists(npy / run / "timeseries.npy"));
  EXPECT_FALSE(fs::exists(npy / run / "timeseries.csv"));
  const TimeseriesTable a = ReadTimeseries((csv / run).string());
  const TimeseriesTable b = ReadTimeseries((npy / run).string());
  EXPECT_EQ(a.names, ExpandColumns(kTimeseriesColumns, 7, 2));  // with q_ref
  EXPECT_EQ(a.names, b.names);
  ASSERT_EQ(a.values.rows(), b.values.rows());
  ASSERT_GT(a.values.rows(), 8000);
  EXPECT_TRUE((a.values.cast<float>().array() == b.values.cast<float>().array()).all());
  // the format: the header padded to 64 bytes, then rows x columns float32
  const std::string bytes = Slurp(npy / run / "timeseries.npy");
  const size_t header = static_cast<unsigned char>(bytes[8]) +
                        256 * static_cast<size_t>(static_cast<unsigned char>(bytes[9]));
  EXPECT_EQ((10 + header) % 64, 0u);
  EXPECT_EQ(bytes[10 + header - 1], '\n');
  EXPECT_EQ(bytes.size(), 10 + header + 4 * a.values.size());
  // numpy reads it, fields named as the CSV's header
  const auto numpy = Shell("/usr/bin/python3 -c \"import numpy; t = numpy.load('" +
                           (npy / run / "timeseries.npy").string() +
                           "'); print(','.join(t.dtype.names), t.shape[0])\"");
  ASSERT_EQ(numpy.code, 0) << numpy.output;
  std::string names;
  for (const std::string& n : a.names) names += (names.empty() ? "" : ",") + n;
  EXPECT_EQ(numpy.output, names + " " + std::to_string(a.values.rows()) + "\n");
  // a resumed batch finds the run finished; the report draws from it
  const auto before = fs::last_write_time(npy / run / "summary.json");
  ASSERT_EQ(Shell(batch + npy.string() + " --timeseries-format npy --resume").code, 0);
  EXPECT_EQ(fs::last_write_time(npy / run / "summary.json"), before);
  ASSERT_EQ(Shell(kTestbed + " report " + npy.string()).code, 0);
  EXPECT_TRUE(fs::exists(npy / "figures" / "case_IV_path.png"));
  EXPECT_TRUE(fs::exists(npy / "figures" / "whiteboard_cases.png"));
}

TEST(Readme, ItsFormatAndKeySectionsAreWhatTheTestbedPrints) {
  // tools/readme.sh rewrites both blocks from the commands
  EXPECT_EQ(ReadmeBlock("testbed keys"), OutputKeysMarkdown()) << "run tools/readme.sh";
  auto printed = Shell("cd " + kSource + " && " + kTestbed + " scenario scenarios/minimal.yaml");
  ASSERT_EQ(printed.code, 0) << printed.output;
  // the model's absolute path, as a run's scenario.yaml records it, is this checkout's
  std::string text = printed.output;
  for (size_t at; (at = text.find(kSource + "/")) != std::string::npos;)
    text.replace(at, kSource.size() + 1, "/path/to/testbed/");
  EXPECT_EQ(ReadmeBlock("testbed scenario scenarios/minimal.yaml"), text) << "run tools/readme.sh";
}

}  // namespace output_keys_test
}  // namespace sim
