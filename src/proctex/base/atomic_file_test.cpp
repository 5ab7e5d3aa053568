#include "proctex/base/atomic_file.h"

#include <gtest/gtest.h>

#include <fstream>

#include "proctex/base/error.h"

namespace proctex {
namespace fs = std::filesystem;

namespace {
fs::path fresh_dir(const char* name) {
  fs::path dir = fs::temp_directory_path() / ("proctex_atomic_" + std::string(name));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}
}  // namespace

TEST(AtomicFile, WritesThroughATemporaryThatIsRenamed) {
  fs::path dir = fresh_dir("ok");
  fs::path target = dir / "out.txt";
  write_file_atomically(target, [&](const fs::path& temp) {
    EXPECT_NE(temp, target);
    EXPECT_EQ(temp.extension(), ".txt");
    std::ofstream(temp) << "hello";
    EXPECT_FALSE(fs::exists(target));
  });
  std::ifstream in(target);
  std::string text;
  in >> text;
  EXPECT_EQ(text, "hello");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
}

TEST(AtomicFile, AFailingWriterLeavesNothingBehind) {
  fs::path dir = fresh_dir("fail");
  fs::path target = dir / "out.png";
  EXPECT_THROW(write_file_atomically(target,
                                     [&](const fs::path& temp) {
                                       std::ofstream(temp) << "partial";
                                       throw std::runtime_error("boom");
                                     }),
               std::runtime_error);
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST(AtomicFile, AMissingDirectoryIsAUserErrorNamingIt) {
  try {
    write_file_atomically("/nonexistent_dir_xyz/out.png", [](const fs::path&) {});
    FAIL();
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent_dir_xyz"), std::string::npos);
  }
}

}  // namespace proctex
