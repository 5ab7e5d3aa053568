#pragma once
// Options of the image a command writes, shared by bake, render, noise and rd: --compression.
#include <CLI/CLI.hpp>

#include <string>

#include "proctex/image/image_io.h"

namespace proctex::cli {

void add_compression_option(CLI::App* command, std::string& compression);

// The write options for `output`; UserError when --compression is given for anything but .exr,
// or names no method.
image::WriteOptions write_options(const std::string& compression, const std::string& output);

}  // namespace proctex::cli
