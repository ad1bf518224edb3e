// The controller plugin: the bilinear MPC and the tension mapping behind the stylet controller ABI.

#include <cmath>
#include <string>

#include "controller/bilinear_mpc.hpp"
#include "plugins/plugin_config.hpp"
#include "plugins/plugin_guard.hpp"

namespace stylet {
namespace {

MpcSettings readMpcSettings(const YAML::Node& config) {
  const std::string p = "controller";
  MpcSettings s;
  s.horizon = readInteger(config, "horizon", p);
  s.sample_time_s = readNumber(config, "sample_time_s", p);
  const std::string model = readString(config, "prediction_model", p);
  const auto discretization = parseDiscretization(model);
  if (!discretization) throw ConfigError(p + ".prediction_model: expected euler, euler_normalized or exact");
  s.prediction_model = *discretization;
  const auto mode = parseReferenceMode(readString(config, "reference_mode", p));
  if (!mode) throw ConfigError(p + ".reference_mode: expected preview or held");
  s.reference_mode = *mode;
  const auto space = parseInputSpace(readString(config, "input_space", p));
  if (!space) throw ConfigError(p + ".input_space: expected virtual or tensions");
  s.input_space = *space;
  s.position_weight = readVector3(config, "position_weight", p);
  s.virtual_input_weight = readVector3(config, "virtual_input_weight", p);
  s.tension_space_speed_weight = readNumber(config, "tension_space_speed_weight", p);
  s.tension_space_tension_weight = readNumber(config, "tension_space_tension_weight", p);
  s.min_insertion_speed_mm_per_s = readNumber(config, "min_insertion_speed_mm_per_s", p);
  s.max_insertion_speed_mm_per_s = readNumber(config, "max_insertion_speed_mm_per_s", p);
  s.max_bend_rate_rad_per_s = readNumber(config, "max_bend_rate_rad_per_s", p);
  const YAML::Node solver = config["solver"];
  s.solver.algorithm = readString(solver, "algorithm", p + ".solver");
  s.solver.relative_x_tolerance = readNumber(solver, "relative_x_tolerance", p + ".solver");
  s.solver.relative_cost_tolerance = readNumber(solver, "relative_cost_tolerance", p + ".solver");
  s.solver.max_evaluations = readInteger(solver, "max_evaluations", p + ".solver");
  s.solver.max_time_s = readNumber(solver, "max_time_s", p + ".solver");
  return s;
}

struct MpcInstance {
  MpcInstance(const MpcSettings& settings, const TensionMappingParameters& mapping)
      : mpc(settings, TensionMapping(mapping)) {}
  BilinearMpc mpc;
  std::string last_error;
};

void* create(const char* config_text, char* error, size_t capacity) {
  return guardedCreate(error, capacity, [&] {
    try {
      const YAML::Node config = parseConfigText(config_text);
      const MpcSettings settings =
          readMpcSettings(config);  // read in key order, so errors come in that order
      return new MpcInstance(settings, readTensionMapping(config["mapping"], "controller.mapping"));
    } catch (const std::invalid_argument& e) {
      throw ConfigError(std::string("controller: ") + e.what());
    }
  });
}

void destroy(void* instance) { delete static_cast<MpcInstance*>(instance); }

uint32_t previewLength(const void* instance) {
  return static_cast<uint32_t>(static_cast<const MpcInstance*>(instance)->mpc.previewLength());
}

stylet_status reset(void* instance) {
  auto* self = static_cast<MpcInstance*>(instance);
  return guardedCall(self->last_error, STYLET_INTERNAL_ERROR, [&] {
    self->mpc.reset();
    return STYLET_OK;
  });
}

stylet_status update(void* instance, const stylet_measurement* measurement,
                     const double* reference_preview_mm, uint32_t preview_count, stylet_command* command,
                     stylet_controller_report* report) {
  auto* self = static_cast<MpcInstance*>(instance);
  return guardedCall(self->last_error, STYLET_INTERNAL_ERROR, [&] {
    *command = stylet_command{};
    *report = stylet_controller_report{};
    for (double& v : report->planned_tip_position_mm) v = std::nan("");
    if (measurement == nullptr || reference_preview_mm == nullptr ||
        preview_count != static_cast<uint32_t>(self->mpc.previewLength())) {
      self->last_error =
          "update: reference preview must have " + std::to_string(self->mpc.previewLength()) + " points";
      return STYLET_INVALID_INPUT;
    }
    const uint32_t needed = STYLET_MEASURED_TIP_POSITION | STYLET_MEASURED_TIP_DIRECTION;
    if ((measurement->valid_fields & needed) != needed) {
      self->last_error = "update: the measurement has no tip position and direction";
      return STYLET_INVALID_INPUT;
    }
    const TipState state = makeTipState(Eigen::Vector3d(measurement->tip_position_mm),
                                        Eigen::Vector3d(measurement->tip_direction));
    const Eigen::Map<const Eigen::Matrix3Xd> preview(reference_preview_mm, 3, preview_count);
    const MpcStepResult result = self->mpc.solve(state, preview);
    report->solver_status = static_cast<uint32_t>(result.status);
    report->iterations = static_cast<uint32_t>(result.evaluations);
    report->cost = result.cost;
    if (result.status == MpcStatus::invalid_input) {
      self->last_error = "update: non-finite measurement or reference";
      return STYLET_INVALID_INPUT;
    }
    if (result.status == MpcStatus::solver_failure && !std::isfinite(result.cost)) {
      self->last_error = "update: the solver found no finite solution";
      return STYLET_SOLVER_FAILURE;
    }
    command->insertion_speed_mm_per_s = result.virtual_input(0);
    command->bend_rate_rad_per_s[0] = result.virtual_input(1);
    command->bend_rate_rad_per_s[1] = result.virtual_input(2);
    for (int j = 0; j < 3; ++j) {
      command->tendon_tension_N[j] = result.tensions.tensions_N(j);
      if (result.tensions.saturated[static_cast<std::size_t>(j)])
        report->flags |= STYLET_REPORT_TENSION_SATURATED;
    }
    if (!result.tensions.reachable) report->flags |= STYLET_REPORT_TENSIONS_UNREACHABLE;
    return STYLET_OK;
  });
}

const char* statusName(uint32_t status) {
  if (status > static_cast<uint32_t>(MpcStatus::invalid_input)) return "unknown";
  return mpcStatusName(static_cast<MpcStatus>(status)).data();
}

const char* lastError(const void* instance) {
  return static_cast<const MpcInstance*>(instance)->last_error.c_str();
}

const stylet_controller_api kApi = {
    STYLET_PLUGIN_ABI_VERSION,
    sizeof(stylet_controller_api),
    "bilinear_mpc",
    "Bilinear MPC of the OncoReach stylet (virtual or tension input space), NLopt, with tendon mapping",
    &create,
    &destroy,
    &previewLength,
    &reset,
    &update,
    &statusName,
    &lastError,
};

}  // namespace
}  // namespace stylet

extern "C" STYLET_EXPORT const stylet_controller_api* stylet_controller_entry(void) { return &stylet::kApi; }
