// libFuzzer target: any bytes as a study file, read beside the project's scenarios (its folder holds links
// to scenarios/*, so the shipped studies' relative paths resolve and the reader goes past them). Reading
// either succeeds or throws StudyFileError; anything else (another exception, a crash, a sanitizer report,
// a hang, a walk that grows with the uses) is a bug.

#include <filesystem>

#include "apps/study/study_definition.hpp"
#include "fuzz/fuzz_input_file.hpp"

namespace {

std::filesystem::path studyFolder() {
  static const std::filesystem::path dir = [] {
    const std::filesystem::path& root = stylet::fuzz::inputFolder();
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(STYLET_SOURCE_DIR "/scenarios", ec))
      if (entry.is_directory() && entry.path().filename() != "studies")
        std::filesystem::create_directory_symlink(entry.path(), root / entry.path().filename(), ec);
    std::filesystem::create_directories(root / "studies", ec);
    return root / "studies";
  }();
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (stylet::fuzz::namesASharedLibrary(data, size)) return -1;  // not added to the corpus
  const std::filesystem::path file =
      stylet::fuzz::writeInputFile(data, size, "studies/study.yaml", studyFolder().parent_path());
  try {
    const stylet::StudyDefinition study = stylet::readStudyFile(file);
    (void)study.runCount();
    (void)study.expressionNames();
  } catch (const stylet::StudyFileError&) {
  }
  return 0;
}
