// Every input a fuzzer found (fuzz/regressions/TARGET/), replayed the way its fuzz target reads
// it: each must now give a UserError naming the file, quickly, and nothing worse. The first byte
// picks the format, as in fuzz/mesh_fuzzer.cpp and fuzz/image_fuzzer.cpp.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "proctex/base/error.h"
#include "proctex/image/image_io.h"
#include "proctex/mesh/mesh_io.h"

#ifndef PROCTEX_FUZZ_REGRESSIONS
#error "PROCTEX_FUZZ_REGRESSIONS must name fuzz/regressions"
#endif

namespace proctex {
namespace {
namespace fs = std::filesystem;

std::vector<std::pair<std::string, std::string>> findings(const std::string& target) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& entry : fs::directory_iterator(fs::path(PROCTEX_FUZZ_REGRESSIONS) / target)) {
    std::ifstream in(entry.path(), std::ios::binary);
    out.emplace_back(entry.path().filename().string(),
                     std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()));
  }
  return out;
}

TEST(FuzzRegressions, MeshFindingsAreErrors) {
  static const char* kNames[] = {"f.obj", "f.ply", "f.off", "f.stl", "f.gltf", "f.glb"};
  const auto inputs = findings("mesh");
  ASSERT_FALSE(inputs.empty());
  for (const auto& [finding, bytes] : inputs) {
    const std::string name = kNames[static_cast<unsigned char>(bytes[0]) % 6];
    try {
      mesh::load_mesh_from_memory(std::string_view(bytes).substr(1), name);
      ADD_FAILURE() << finding << ": read without an error";
    } catch (const UserError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(name + ": ", 0), 0u) << finding << ": " << e.what();
    }
  }
}

TEST(FuzzRegressions, ImageFindingsAreErrors) {
  static const char* kExtensions[] = {".png", ".exr", ".jpg", ".tif", ".npy"};
  const auto inputs = findings("image");
  ASSERT_FALSE(inputs.empty());
  const fs::path dir = fs::temp_directory_path() / ("proctex_fuzz_regressions_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  for (const auto& [finding, bytes] : inputs) {
    const fs::path path = dir / (finding + kExtensions[static_cast<unsigned char>(bytes[0]) % 5]);
    std::ofstream(path, std::ios::binary) << bytes.substr(1);
    try {
      image::read_image(path);
      ADD_FAILURE() << finding << ": read without an error";
    } catch (const UserError& e) {
      EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << finding << ": " << e.what();
    }
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace proctex
