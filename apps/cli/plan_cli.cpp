#include "apps/cli/commands.hpp"
#include "apps/plan/plan_command.hpp"

namespace stylet {

void addPlanCommand(CommandLine& cli) {
  auto o = std::make_shared<PlanOptions>();
  Subcommand plan = cli.add("plan",
                            "Pick the template hole and path that reach anatomy.target_mm with the "
                            "largest clearance from the organs at risk");
  plan.option("scenario", o->scenario, "Scenario YAML file with an anatomy section")
      .required()
      .existingFile();
  addOverridesOption(plan, o->overrides);
  plan.option("--out", o->out_dir,
              "Folder for plan.json, reference.csv and planned.yaml (default results/plan/NAME)");
  plan.option("--segments", o->segments,
              "Lengths of constant tension in each planned path (1-64, default 4)");
  plan.option("--speed", o->speed_mm_per_s,
              "Insertion speed of the planned reference [mm/s] (0.1 to the scenario's max, default 10)");
  plan.option("--buffer", o->buffer_mm, "Clearance kept beyond each margin [mm] (0-100, default 0.5)");
  plan.runs([o] { return runPlanCommand(*o); });
}

}  // namespace stylet
