#include "proctex/base/companion_files.h"

#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <fstream>

namespace proctex {
namespace fs = std::filesystem;

namespace {

// Sets an environment variable for one test, restoring the old value after.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old, had_ = true;
    setenv(name, value, 1);
  }
  ~ScopedEnv() { had_ ? setenv(name_, old_.c_str(), 1) : unsetenv(name_); }

 private:
  const char* name_;
  std::string old_;
  bool had_ = false;
};

fs::path program_dir() { return fs::read_symlink("/proc/self/exe").parent_path(); }

}  // namespace

TEST(CompanionFiles, LookInTheVariableThenBesideTheProgramThenItsInstallDirThenTheBuild) {
  const ScopedEnv env("PROCTEX_COMPANION_DIR", "/opt/given");
  const std::vector<fs::path> list = companion_candidates("helper", "/build/dir/helper");
  // The test binary holds this code itself, so "this binary" and the program are one: no repeats.
  ASSERT_EQ(list.size(), 4u);
  EXPECT_EQ(list[0], fs::path("/opt/given/helper"));
  EXPECT_EQ(list[1], program_dir() / "helper");
  EXPECT_EQ(list[2], (program_dir() / companion_install_dir() / "helper").lexically_normal());
  EXPECT_EQ(list[3], fs::path("/build/dir/helper"));
  EXPECT_EQ(companion_install_dir().substr(0, 3), "../");
}

TEST(CompanionFiles, AnEmptyVariableOrBuiltPathAddsNothing) {
  const ScopedEnv env("PROCTEX_COMPANION_DIR", "");
  EXPECT_EQ(companion_candidates("helper", {}).size(), 2u);
}

TEST(CompanionFiles, FindTakesTheFirstFileThatExistsAndTheMessageListsThePlaces) {
  const fs::path dir = fs::temp_directory_path() / ("companion_test_" + std::to_string(getpid()));
  fs::create_directories(dir / "given");
  std::ofstream(dir / "built") << "x";
  {
    const ScopedEnv env("PROCTEX_COMPANION_DIR", (dir / "given").c_str());
    EXPECT_EQ(find_companion("built", dir / "built"), dir / "built");  // not in given/: the build's
    std::ofstream(dir / "given" / "built") << "x";
    EXPECT_EQ(find_companion("built", dir / "built"), dir / "given" / "built");
    EXPECT_FALSE(find_companion("absent", dir / "absent"));
    const std::string message = missing_companion_message("cannot do it", "absent", dir / "absent");
    EXPECT_EQ(message.rfind("cannot do it: absent was not found", 0), 0u) << message;
    EXPECT_NE(message.find("\n  " + (dir / "given" / "absent").string()), std::string::npos) << message;
    EXPECT_NE(message.find("\n  " + (dir / "absent").string()), std::string::npos) << message;
  }
  fs::remove_all(dir);
}

}  // namespace proctex
