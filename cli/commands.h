#pragma once
// Each subcommand lives in its own file and registers itself on the top-level app. A command's
// callback throws proctex::UserError for bad input; main() turns that into one line on stderr
// and exit status 2.
#include <CLI/CLI.hpp>
#include <filesystem>
#include <string>

namespace proctex::cli {

void add_noise_command(CLI::App& app);
void add_spectrum_command(CLI::App& app);
void add_bake_command(CLI::App& app);
void add_run_ir_command(CLI::App& app);
void add_check_command(CLI::App& app);
void add_glsl_command(CLI::App& app);
void add_serve_command(CLI::App& app);
// The editor page `proctex serve` serves: $PROCTEX_WEB_DIR, else an installed program's
// P/share/proctex/web, else the build's bundle.
std::filesystem::path web_directory();
// `proctex --version`: the version and where the program found its companion files.
std::string version_text();
void add_info_command(CLI::App& app);
void add_ir_command(CLI::App& app);
void add_maketx_command(CLI::App& app);
void add_merge_command(CLI::App& app);
void add_jobs_command(CLI::App& app);
void add_rd_command(CLI::App& app);
void add_render_command(CLI::App& app);
void add_surface_command(CLI::App& app);
void add_synth_command(CLI::App& app);
void add_synth_score_command(CLI::App& app);

}  // namespace proctex::cli
