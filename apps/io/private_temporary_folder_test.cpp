#include "apps/io/private_temporary_folder.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <fstream>

namespace stylet {
namespace {

TEST(PrivateTemporaryFolder, EachIsNewAndPrivateAndGoesWithWhatItHolds) {
  std::filesystem::path first_path;
  {
    const PrivateTemporaryFolder first("stylet-test"), second("stylet-test");
    first_path = first.path();
    EXPECT_NE(first.path(), second.path());
    struct stat info {};
    ASSERT_EQ(stat(first.path().c_str(), &info), 0);
    EXPECT_TRUE(S_ISDIR(info.st_mode));
    EXPECT_EQ(info.st_mode & 0777, 0700u);
    std::ofstream(first.path() / "log") << "text";
  }
  EXPECT_FALSE(std::filesystem::exists(first_path));
}

TEST(PrivateTemporaryFolder, AnUnwritableTemporaryFolderIsAnErrorNamingIt) {
  const char* old = std::getenv("TMPDIR");
  const std::string kept = old ? old : "";
  setenv("TMPDIR", "/proc/no-such-place", 1);
  EXPECT_THROW(PrivateTemporaryFolder("stylet-test"), std::runtime_error);
  if (old)
    setenv("TMPDIR", kept.c_str(), 1);
  else
    unsetenv("TMPDIR");
}

}  // namespace
}  // namespace stylet
