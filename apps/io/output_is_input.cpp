#include "apps/io/output_is_input.hpp"

#include "apps/io/command_input_error.hpp"

namespace stylet {
namespace {

namespace fs = std::filesystem;

bool samePlace(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec)) return fs::equivalent(a, b, ec);  // links and spellings
  const fs::path ca = fs::weakly_canonical(a, ec), cb = fs::weakly_canonical(b, ec);
  return !ca.empty() && ca == cb;
}

}  // namespace

void refuseOutputThatIsAnInput(const std::string& option, const fs::path& output,
                               const std::vector<NamedInput>& inputs) {
  for (const NamedInput& input : inputs)
    if (!input.path.empty() && samePlace(output, input.path))
      throw CommandInputError(option + " " + output.string() + " is " + input.role + " (" +
                              input.path.string() +
                              "): writing it would destroy an input; choose another path");
}

}  // namespace stylet
