#include "apps/command/start_state_confirmation.hpp"

#include "apps/io/interruption.hpp"

namespace stylet {

std::optional<std::string> confirmStartState(const std::string& run_name, const std::string& plant_name,
                                             std::istream& answers, std::ostream& prompt_to) {
  prompt_to << "run " << run_name << " on " << plant_name
            << ": put the stylet at its start state (retracted, tensions off), then type yes: " << std::flush;
  std::string answer;
  const bool read = static_cast<bool>(std::getline(answers, answer));
  if (interruptionRequested()) return std::string(interruptionText());
  if (!read) return std::string("no answer (the input ended)");
  while (!answer.empty() && (answer.back() == '\r' || answer.back() == ' ')) answer.pop_back();
  if (answer != "yes") return "the answer was '" + answer + "', not yes";
  return std::nullopt;
}

}  // namespace stylet
