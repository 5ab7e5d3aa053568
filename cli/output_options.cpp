#include "cli/output_options.h"

#include <filesystem>

#include "proctex/base/error.h"

namespace proctex::cli {

void add_compression_option(CLI::App* command, std::string& compression) {
  command->add_option("--compression", compression,
                      "EXR output's compression: zip (default), none, rle, zips, piz (lossless); pxr24, dwaa, "
                      "dwab (lossy)");
}

image::WriteOptions write_options(const std::string& compression, const std::string& output) {
  image::WriteOptions options;
  if (compression.empty()) return options;
  std::string ext = std::filesystem::path(output).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext != ".exr") throw UserError("--compression " + compression + ": applies to .exr output, not '" + output + "'");
  options.exr_compression = image::parse_exr_compression(compression);
  return options;
}

}  // namespace proctex::cli
