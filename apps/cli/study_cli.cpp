#include "apps/cli/commands.hpp"
#include "apps/study/study_command.hpp"
#include "apps/study/study_report.hpp"

namespace stylet {

void addStudyCommand(CommandLine& cli) {
  Subcommand study = cli.add("study", "Studies: many runs over factors, sampled, replicated and tabulated");
  {
    auto o = std::make_shared<StudyCommandOptions>();
    Subcommand validate =
        study.add("validate", "Check a study file and its scenarios without running anything");
    validate.option("study", o->study_file, "Study YAML file (format: stylet-study/1)")
        .required()
        .existingFile();
    validate.runs([o] { return runStudyValidateCommand(*o); });
  }
  {
    auto o = std::make_shared<StudyCommandOptions>();
    Subcommand run = study.add("run", "Run a study (each run its own process; resumes a stopped study)");
    run.option("study", o->study_file, "Study YAML file (format: stylet-study/1)").required().existingFile();
    run.option("-j,--jobs", o->jobs, "Runs at a time (0: one per core)").range(0, 4096);
    run.option("--out", o->out_dir, "Study folder (default results/studies/NAME)");
    run.runs([o] { return runStudyRunCommand(*o); });
  }
  {
    auto dir = std::make_shared<std::string>();
    auto no_plots = std::make_shared<bool>(false);
    Subcommand report = study.add(
        "report", "Aggregate a study folder: success rates with intervals, metric quantiles, plots");
    report.option("dir", *dir, "Study folder (written by stylet study run)").required().existingDirectory();
    report.flag("--no-plots", *no_plots, "Write the summary files only");
    report.runs([dir, no_plots] { return runStudyReportCommand(*dir, !*no_plots); });
  }
}

}  // namespace stylet
