// The surfaces a careful user and a hostile file reach: study files (names, paths, expressions, uses,
// variables files), study and run folders that hold files we did not write, plan options, summaries and
// study records of another shape, meshes with an inside turned out, runs that end outside their target, and
// a simulated run on a busy machine (determinism_cli_test.cpp). Each case ends with a known exit code (0, 1,
// 2), never a crash, a hang, a shell or a lost file.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "tests/cli_helpers.hpp"

namespace {

namespace fs = std::filesystem;

using ::stylet::test::fileText;
using ::stylet::test::freshDir;
using ::stylet::test::Result;
using ::stylet::test::runStylet;
using ::stylet::test::shell;
using ::stylet::test::summary;

const fs::path kSource = STYLET_SOURCE_DIR;

Result runBounded(const std::string& arguments, int seconds = 60) {
  return ::stylet::test::runStyletWithin(arguments, seconds);
}

bool aKnownExit(int code) { return code == 0 || code == 1 || code == 2; }

const std::string kStudyHead = "format: stylet-study/1\nscenarios: [" +
                               (kSource / "scenarios/paper/fixed_target_1.yaml").string() + "]\n";

// Every file in tests/broken_studies: refused by validate and run alike, naming the file, with nothing run
// and no shell started.
class EveryBrokenStudy : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryBrokenStudy, IsRefusedNamingItsFileWithExit2AndNothingWritten) {
  const fs::path file = kSource / "tests/broken_studies" / GetParam();
  const fs::path out = freshDir("broken_study_" + file.stem().string());
  fs::remove("/tmp/stylet_pwned");
  for (const std::string& command :
       {"study validate " + file.string(), "study run " + file.string() + " --out " + out.string(),
        "study submit --slurm " + file.string() + " --out " + out.string()}) {
    const Result r = runBounded(command, 30);
    EXPECT_EQ(r.exit_code, 2) << command << "\n" << r.output;
    EXPECT_NE(r.output.find("error: "), std::string::npos) << r.output;
    EXPECT_LT(r.output.size(), 2000u) << "a refusal is a few lines";
    EXPECT_FALSE(fs::exists(out)) << command;
  }
  EXPECT_FALSE(fs::exists("/tmp/stylet_pwned")) << "the study's name ran as a command";
}

std::vector<std::string> brokenStudies() {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(kSource / "tests/broken_studies"))
    if (entry.path().extension() == ".yaml") names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

INSTANTIATE_TEST_SUITE_P(Files, EveryBrokenStudy, ::testing::ValuesIn(brokenStudies()),
                         [](const auto& test_info) {
                           std::string name = fs::path(test_info.param).stem().string();
                           for (char& c : name)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return name;
                         });

TEST(BrokenStudies, TheReasonOfEachIsTheOneItWasWrittenFor) {
  const std::vector<std::pair<std::string, std::string>> expected = {
      {"01_name_with_a_line_break.yaml", "name: expected a name"},
      {"02_name_that_is_a_path.yaml", "holds a '/'"},
      {"03_derived_expression_nested_too_deep.yaml", "nested deeper than 64"},
      {"04_variables_file_is_a_folder.yaml", "not a regular file"},
      {"05_uses_diamond_expands_exponentially.yaml", "the uses reach more than 64 studies"},
      {"06_factor_key_with_equals.yaml", "expected a scenario key path"},
      {"07_scenario_path_with_a_line_break.yaml", "holds a control character"}};
  for (const auto& [file, why] : expected) {
    const Result r = runBounded("study validate " + (kSource / "tests/broken_studies" / file).string(), 30);
    EXPECT_NE(r.output.find(why), std::string::npos) << file << "\n" << r.output;
  }
  EXPECT_EQ(brokenStudies().size(), expected.size()) << "a new broken study needs its reason here";
}

TEST(HostileStudy, AVariablesFileThatIsAFifoIsRefusedWithoutWaitingOnIt) {
  const fs::path dir = freshDir("fifo_variables", true);
  ASSERT_EQ(mkfifo((dir / "values.yaml").c_str(), 0600), 0);
  std::ofstream(dir / "study.yaml") << kStudyHead << "variables:\n  c: {file: values.yaml, key: a}\n";
  const Result r = runBounded("study validate " + (dir / "study.yaml").string(), 20);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("not a regular file"), std::string::npos) << r.output;
}

// The diamond of broken_studies is refused at once; here, that a legal diamond (the same study used twice,
// each reached once) still reads, each file once.
TEST(HostileStudy, AStudyUsedTwiceByTheSameStudyReadsAsTwoUses) {
  const fs::path dir = freshDir("diamond_ok", true);
  std::ofstream(dir / "used.yaml") << kStudyHead;
  std::ofstream(dir / "study.yaml") << kStudyHead << "uses: {left: used.yaml, right: used.yaml}\n";
  const Result r = runBounded("study validate " + (dir / "study.yaml").string(), 20);
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

TEST(HostileStudy, AStudyFolderRecordOfAnImpossibleRunCountIsRefusedBeforeAnythingIsWalked) {
  for (const char* runs : {"10000000000", "18446744073709551621", "-3", "1.5", "\"7\""}) {
    const fs::path dir =
        freshDir("record_" + std::to_string(std::hash<std::string>{}(std::string(runs))), true);
    std::ofstream(dir / "study.json")
        << R"({"format": "stylet-study-folder/1", "study": "s", "study_file": "s.yaml",
      "fingerprint": "x", "state_column": 5, "runs": )"
        << runs << "}\n";
    const Result status = runBounded("study status " + dir.string(), 20);
    EXPECT_EQ(status.exit_code, 2) << runs << "\n" << status.output;
    EXPECT_NE(status.output.find("runs: expected a whole number of runs"), std::string::npos)
        << status.output;
    EXPECT_EQ(runBounded("study report " + dir.string(), 20).exit_code, 2) << runs;
  }
}

// `study status` asks squeue with its output in a temporary file: never one at a fixed name that a link
// planted in $TMPDIR could point elsewhere.
TEST(HostileStudy, StudyStatusWritesThroughNoLinkPlantedInTheTemporaryFolder) {
  const fs::path dir = freshDir("status_tmp", true);
  std::ofstream(dir / "study.yaml") << kStudyHead;
  ASSERT_EQ(
      runBounded("study run " + (dir / "study.yaml").string() + " --out " + (dir / "out").string()).exit_code,
      0);
  fs::create_directories(dir / "out/slurm");
  std::ofstream(dir / "out/slurm/jobs.txt") << "4242 submit-1.sbatch 0\n";
  fs::create_directories(dir / "bin");
  std::ofstream(dir / "bin/squeue") << "#!/bin/sh\necho RUNNING\n";
  fs::permissions(dir / "bin/squeue", fs::perms::owner_all);
  fs::create_directories(dir / "tmp");
  std::ofstream(dir / "precious.txt") << "keep";
  // The names an earlier stylet used: one per process id, for the ids the next processes are likely to get.
  for (int pid = getpid(); pid < getpid() + 3000; ++pid)
    fs::create_symlink(dir / "precious.txt", dir / "tmp" / ("stylet-squeue-" + std::to_string(pid) + ".log"));
  const Result r = shell("TMPDIR=" + (dir / "tmp").string() + " PATH=" + (dir / "bin").string() + ":$PATH " +
                         STYLET_BINARY + " study status " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("1 task(s) in the queue"), std::string::npos) << r.output;
  EXPECT_EQ(fileText(dir / "precious.txt"), "keep");
  std::size_t left = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(dir / "tmp")) ++left;
  EXPECT_EQ(left, 3000u) << "the private temporary folder is removed";
}

// Files of a result's name that no run wrote: neither `study run --out` nor `stylet run --out` removes them.
TEST(OwnFilesOnly, AStudyIntoAFolderOfTheUsersFilesKeepsThemWhetherItRunsOrIsRefused) {
  const fs::path dir = freshDir("study_users_files", true);
  std::ofstream(dir / "study.yaml") << kStudyHead << "set: {steps: 5, outputs.plots: false}\n";
  const std::vector<std::string> names = {"log.csv", "summary.json", "calibration.yaml", "events.log"};
  for (const fs::path& out : {dir / "mine", dir / "other_study"}) {
    fs::create_directories(out);
    for (const auto& name : names) std::ofstream(out / name) << "the user's " << name;
  }
  std::ofstream(dir / "other_study/study.json")
      << R"({"format": "stylet-study-folder/1", "study": "other", "study_file": "o.yaml", "fingerprint": "f",
             "runs": 1, "state_column": 5})";
  const Result refused =
      runBounded("study run " + (dir / "study.yaml").string() + " --out " + (dir / "other_study").string());
  EXPECT_EQ(refused.exit_code, 2) << refused.output;
  const Result ran =
      runBounded("study run " + (dir / "study.yaml").string() + " --out " + (dir / "mine").string());
  EXPECT_EQ(ran.exit_code, 0) << ran.output;
  for (const fs::path& out : {dir / "mine", dir / "other_study"})
    for (const auto& name : names) EXPECT_EQ(fileText(out / name), "the user's " + name) << out / name;
}

TEST(OwnFilesOnly, AStudyIntoTheFolderOfItsOwnFileKeepsTheFile) {
  const fs::path dir = freshDir("study_into_input", true);
  // A study file that bears a result's name, run with --out its own folder.
  const std::string study = kStudyHead + "set: {steps: 5, outputs.plots: false}\n";
  std::ofstream(dir / "calibration.yaml") << study;
  const Result r = runBounded("study run " + (dir / "calibration.yaml").string() + " --out " + dir.string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(fileText(dir / "calibration.yaml"), study);
}

TEST(OwnFilesOnly, ARunIntoTheFolderOfItsOwnInputKeepsTheInput) {
  const fs::path dir = freshDir("run_into_input", true);
  ASSERT_EQ(
      runBounded("run scenarios/paper/fixed_target_1.yaml --set steps=5 --set outputs.plots=false --out " +
                 dir.string())
          .exit_code,
      0);
  // The earlier run's resolved scenario, run again into its own folder: it would be removed as a result.
  const std::string resolved = fileText(dir / "scenario.resolved.yaml");
  const Result again =
      runBounded("run " + (dir / "scenario.resolved.yaml").string() + " --out " + dir.string());
  EXPECT_EQ(again.exit_code, 2) << again.output;
  EXPECT_NE(again.output.find("is an input of this command"), std::string::npos) << again.output;
  EXPECT_EQ(fileText(dir / "scenario.resolved.yaml"), resolved);
  // A user's scenario that happens to bear a result's name, in a folder no run wrote.
  const fs::path mine = freshDir("run_into_users_folder", true);
  fs::copy_file("scenarios/paper/fixed_target_1.yaml", mine / "calibration.yaml");
  const Result users = runBounded("run " + (mine / "calibration.yaml").string() + " --out " + mine.string());
  EXPECT_EQ(users.exit_code, 2) << users.output;
  EXPECT_EQ(fileText(mine / "calibration.yaml"), fileText("scenarios/paper/fixed_target_1.yaml"));
  // Calibration paths read from the folder the calibration writes into.
  const fs::path cal = freshDir("calibrate_into_input", true);
  std::ofstream(cal / "paths.csv") << "tendon,tension_N,x_mm,y_mm,z_mm\n1,2,0,0,0\n1,2,0,0.5,20\n";
  const Result calibrate = runBounded("calibrate scenarios/multibody/calibration.yaml --trajectories " +
                                      (cal / "paths.csv").string() + " --out " + cal.string());
  EXPECT_TRUE(aKnownExit(calibrate.exit_code)) << calibrate.output;
  EXPECT_TRUE(fs::exists(cal / "paths.csv"));
}

TEST(PlanOptions, EveryOptionOutOfItsRangeIsRefusedWithExit2AndNothingWritten) {
  const fs::path out = freshDir("plan_ranges");
  for (const std::string option :
       {"--buffer nan", "--buffer -1e9", "--buffer 1e9", "--speed inf", "--speed 0", "--speed -5",
        "--speed 1e6", "--speed nan", "--segments 0", "--segments 100000"}) {
    const Result r =
        runBounded("plan scenarios/anatomy/cervix_geometric.yaml " + option + " --out " + out.string(), 30);
    EXPECT_EQ(r.exit_code, 2) << option << "\n" << r.output;
    EXPECT_NE(r.output.find("expected"), std::string::npos) << option << "\n" << r.output;
    EXPECT_FALSE(fs::exists(out)) << option;
  }
}

TEST(ShapeOfFiles, SummariesOfAnotherShapeAreBadInputForSummarizeAndBenchCompare) {
  const fs::path dir = freshDir("summary_shapes", true);
  const std::vector<std::string> shapes = {"[1, 2, 3]", "{\"scenario\": 5, \"state\": \"finished\"}",
                                           "{\"state\": \"finished\"}", "\"text\"", "{}"};
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    const fs::path run = dir / ("run" + std::to_string(i));
    fs::create_directories(run);
    std::ofstream(run / "summary.json") << shapes[i];
    const Result s = runBounded("summarize " + run.string(), 20);
    EXPECT_EQ(s.exit_code, 2) << shapes[i] << "\n" << s.output;
    EXPECT_NE(s.output.find("not a run's summary"), std::string::npos) << s.output;
  }
  // A finished run's summary without plugins_sha256 beside a real one: compared, not read out of bounds.
  const fs::path sim = dir / "sim";
  ASSERT_EQ(
      runBounded("run scenarios/paper/fixed_target_1.yaml --set steps=5 --set outputs.plots=false --out " +
                 sim.string())
          .exit_code,
      0);
  const fs::path bench = dir / "bench";
  fs::copy(sim, bench);
  nlohmann::json s = summary(sim);
  s.erase("plugins_sha256");
  std::ofstream(bench / "summary.json") << s.dump();
  const Result compared = runBounded("bench-compare " + bench.string() + " " + sim.string(), 20);
  EXPECT_TRUE(aKnownExit(compared.exit_code)) << compared.output;
  fs::remove(bench / "summary.json");
  ASSERT_EQ(mkfifo((bench / "summary.json").c_str(), 0600), 0);
  const Result fifo = runBounded("summarize " + bench.string(), 20);
  EXPECT_EQ(fifo.exit_code, 2) << fifo.output;
}

TEST(ShapeOfFiles, AStudyReportOfANonUtf8LevelWritesItsSummary) {
  const fs::path dir = freshDir("report_utf8", true);
  std::ofstream(dir / "study.yaml") << kStudyHead << "set: {steps: 5, outputs.plots: false}\n"
                                    << "factors:\n  - {key: controller.horizon, values: [3, 5]}\n";
  const fs::path out = dir / "out";
  ASSERT_EQ(runBounded("study run " + (dir / "study.yaml").string() + " --out " + out.string()).exit_code, 0);
  // The first run's level of the factor (column 6: after run, scenario, sample, replicate, seed), now not
  // UTF-8.
  std::string table = fileText(out / "runs.csv");
  std::size_t at = table.find('\n') + 1;
  for (int comma = 0; comma < 5; ++comma) at = table.find(',', at) + 1;
  table.insert(table.find(',', at), "\xff\xfe");
  std::ofstream(out / "runs.csv", std::ios::binary) << table;
  const Result r = runBounded("study report " + out.string(), 30);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(nlohmann::json::accept(fileText(out / "study_summary.json")));
}

// A run or study folder whose files are FIFOs (or folders): each reader and writer says so and ends, none
// waits for a writer or a reader that never comes.
TEST(ShapeOfFiles, FilesOfAFolderThatAreFifosAreBadInputNotAWait) {
  const fs::path dir = freshDir("fifo_folders", true);
  ASSERT_EQ(
      runBounded("run scenarios/paper/fixed_target_1.yaml --set steps=5 --set outputs.plots=false --out " +
                 (dir / "run").string())
          .exit_code,
      0);
  std::ofstream(dir / "study.yaml") << kStudyHead << "set: {steps: 5, outputs.plots: false}\n";
  ASSERT_EQ(runBounded("study run " + (dir / "study.yaml").string() + " --out " + (dir / "study").string())
                .exit_code,
            0);
  const auto fifoIn = [&](const fs::path& folder, const std::string& file) {
    const fs::path copy = dir / (folder.filename().string() + "_" + fs::path(file).filename().string());
    fs::remove_all(copy);
    fs::copy(folder, copy, fs::copy_options::recursive);
    fs::remove(copy / file);
    EXPECT_EQ(mkfifo((copy / file).c_str(), 0600), 0);
    return copy.string();
  };
  const std::string run = (dir / "run").string();
  const std::vector<std::string> commands = {
      "video " + fifoIn(dir / "run", "log.csv"),
      "summarize " + fifoIn(dir / "run", "summary.json"),
      "bench-compare " + fifoIn(dir / "run", "log.csv") + " " + run,
      "bench-compare " + run + " " + fifoIn(dir / "run", "log.csv"),
      "study status " + fifoIn(dir / "study", "study.json"),
      "study report " + fifoIn(dir / "study", "runs.csv"),
      "study run " + (dir / "study.yaml").string() + " --out " + fifoIn(dir / "study", "runs.csv"),
      "study run " + (dir / "study.yaml").string() + " --out " + fifoIn(dir / "study", "study.json")};
  for (const std::string& command : commands) {
    const Result r = runBounded(command, 30);
    EXPECT_TRUE(r.exit_code == 1 || r.exit_code == 2) << command << "\n" << r.output;
  }
}

TEST(MeshWinding, AnInsideOutMeshIsRefusedSayingSoAndAPartlyFlippedOneToo) {
  const fs::path dir = freshDir("inside_out", true);
  // A tetrahedron wound inward, and the same with one face turned.
  std::ofstream(dir / "inside_out.obj") << "v 0 0 60\nv 10 0 60\nv 0 10 60\nv 0 0 70\n"
                                           "f 1 2 3\nf 1 4 2\nf 1 3 4\nf 2 4 3\n";
  std::ofstream(dir / "flipped.obj") << "v 0 0 60\nv 10 0 60\nv 0 10 60\nv 0 0 70\n"
                                        "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 4 3\n";
  for (const auto& [file, why] : std::vector<std::pair<std::string, std::string>>{
           {"inside_out.obj", "inside out"}, {"flipped.obj", "not wound consistently"}}) {
    const Result r =
        runBounded("validate scenarios/anatomy/cervix_geometric.yaml --set anatomy.organs.fibroid=" +
                       std::string("'{shape: mesh, file: ") + (dir / file).string() + ", margin_mm: 1}'",
                   30);
    EXPECT_EQ(r.exit_code, 2) << file << "\n" << r.output;
    EXPECT_NE(r.output.find(why), std::string::npos) << file << "\n" << r.output;
  }
  // An OBJ whose material file is a FIFO: read without it, in bounded time, and ended by SIGTERM as always.
  std::ofstream(dir / "tetra.obj") << "mtllib pipe.mtl\nv 0 0 60\nv 10 0 60\nv 0 10 60\nv 0 0 70\n"
                                      "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
  ASSERT_EQ(mkfifo((dir / "pipe.mtl").c_str(), 0600), 0);
  const Result fifo =
      runBounded("validate scenarios/anatomy/cervix_geometric.yaml --set anatomy.organs.fibroid=" +
                     std::string("'{shape: mesh, file: ") + (dir / "tetra.obj").string() + ", margin_mm: 1}'",
                 30);
  EXPECT_TRUE(aKnownExit(fifo.exit_code)) << fifo.output;
}

TEST(TruthfulEnds, ARunHeldBehindAnOrganOutsideItsTargetIsAFailureInTheTableTheSummaryAndTheExit) {
  const fs::path dir = freshDir("target_missed");
  const Result r = runBounded(
      "run scenarios/anatomy/cervix_unreachable.yaml --set outputs.plots=false --out " + dir.string(), 120);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("FAILED"), std::string::npos) << r.output;
  const nlohmann::json s = summary(dir);
  EXPECT_EQ(s["state"], "failed");
  EXPECT_FALSE(s["anatomy"]["target_reached"].get<bool>());
  EXPECT_NE(s["stop_reason"].get<std::string>().find("outside anatomy.target_radius_mm = 2.500 mm"),
            std::string::npos)
      << s["stop_reason"];
  const Result table = runBounded("summarize " + dir.string(), 20);
  EXPECT_NE(table.output.find("| failed |"), std::string::npos) << table.output;
  // A fixed target's tolerance: the paper's run ends 0.144 mm from target 1.
  const fs::path fixed = freshDir("tolerance");
  for (const auto& [tolerance, code] : std::vector<std::pair<std::string, int>>{{"0.1", 1}, {"0.2", 0}}) {
    const Result t = runBounded(
        "run scenarios/paper/fixed_target_1.yaml --set outputs.plots=false "
        "--set reference.tolerance_mm=" +
            tolerance + " --out " + fixed.string(),
        60);
    EXPECT_EQ(t.exit_code, code) << tolerance << "\n" << t.output;
    EXPECT_EQ(summary(fixed)["target"]["reached"].get<bool>(), code == 0);
  }
}

}  // namespace
