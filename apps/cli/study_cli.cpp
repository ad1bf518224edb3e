#include <iostream>

#include "apps/cli/commands.hpp"
#include "apps/exit_codes.hpp"
#include "apps/study/slurm_submission.hpp"
#include "apps/study/study_command.hpp"
#include "apps/study/study_report.hpp"
#include "apps/study/study_status.hpp"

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
    run.option("--shard", o->shard, "Run shard I (from 0) of N alone, beside the other shards' hosts: I/N");
    run.runs([o] { return runStudyRunCommand(*o); });
  }
  {
    auto o = std::make_shared<SlurmSubmitOptions>();
    auto slurm = std::make_shared<bool>(false);
    Subcommand submit =
        study.add("submit", "Submit a study to a batch scheduler as a job array of its shards");
    submit.option("study", o->study_file, "Study YAML file (format: stylet-study/1)")
        .required()
        .existingFile();
    submit.flag("--slurm", *slurm, "Submit to Slurm with sbatch (the scheduler supported)");
    submit.option("--out", o->out_dir,
                  "Study folder on a file system the nodes share (default results/studies/NAME)");
    submit.option("--partition", o->partition, "Slurm partition (default: the cluster's)");
    submit.option("--time", o->time_limit, "Time limit of each task, as sbatch --time takes it");
    submit.option("--max-parallel", o->max_parallel, "Tasks running at once (0: as many as Slurm gives)")
        .range(0, 1000000);
    submit.option("--runs-per-task", o->runs_per_task, "Runs per array task (0: at most 1000 tasks)")
        .range(0, 1000000);
    submit.option("--cpus-per-task", o->cpus_per_task, "CPUs of each task, its runs at once").range(1, 4096);
    submit.runs([o, slurm] {
      if (!*slurm) {
        std::cerr << "error: study submit: say which scheduler: --slurm\n";
        return kExitBadInput;
      }
      return runStudySubmitCommand(*o);
    });
  }
  {
    auto dir = std::make_shared<std::string>();
    Subcommand status =
        study.add("status", "Where a study folder stands: runs with results, running, missing");
    status.option("dir", *dir, "Study folder").required().existingDirectory();
    status.runs([dir] { return runStudyStatusCommand(*dir); });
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
