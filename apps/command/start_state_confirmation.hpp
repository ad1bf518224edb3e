#pragma once
/// @file
/// A batch of runs on a plant that cannot reset itself (hardware) starts each run where the last left the
/// needle unless a person puts it back: before each run the command asks, and runs only on "yes".

#include <istream>
#include <optional>
#include <ostream>
#include <string>

namespace stylet {

/// Asks on `prompt_to` whether the plant is at its start state for `run_name` and reads one line from
/// `answers`: nothing when the answer is "yes", otherwise why the run may not start (another answer, the end
/// of the input, an interruption).
std::optional<std::string> confirmStartState(const std::string& run_name, const std::string& plant_name,
                                             std::istream& answers, std::ostream& prompt_to);

}  // namespace stylet
