// The proctex command: parses the subcommand and reports user errors as one line, exit 2.
#include <cstdio>
#include <exception>
#include <string>

#include "cli/commands.h"
#include "cli/texture_loading.h"
#include "proctex/base/atomic_file.h"
#include "proctex/base/error.h"

int main(int argc, char** argv) {
  // A task a scheduler cancels leaves no temporary file behind (base/atomic_file.h).
  proctex::remove_temporary_files_on_termination();
  CLI::App app{"proctex: procedural textures (noise, texture language, rendering)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", proctex::cli::version_text);
  proctex::cli::add_noise_command(app);
  proctex::cli::add_spectrum_command(app);
  proctex::cli::add_bake_command(app);
  proctex::cli::add_run_ir_command(app);
  proctex::cli::add_check_command(app);
  proctex::cli::add_glsl_command(app);
  proctex::cli::add_serve_command(app);
  proctex::cli::add_info_command(app);
  proctex::cli::add_ir_command(app);
  proctex::cli::add_maketx_command(app);
  proctex::cli::add_merge_command(app);
  proctex::cli::add_jobs_command(app);
  proctex::cli::add_rd_command(app);
  proctex::cli::add_render_command(app);
  proctex::cli::add_surface_command(app);
  proctex::cli::add_synth_command(app);
  proctex::cli::add_synth_score_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::string message = e.what();
    for (char& c : message) {
      if (c == '\n') c = ' ';
    }
    std::fprintf(stderr, "proctex: error: %s\n", message.c_str());
    return 2;
  } catch (const proctex::cli::DiagnosticsError& e) {
    // Compiler messages: already one "file:line:col: error: ..." block per problem.
    std::fputs(e.what(), stderr);
    return 1;
  } catch (const proctex::UserError& e) {
    std::fprintf(stderr, "proctex: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "proctex: internal error: %s\n", e.what());
    return 3;
  }
  return 0;
}
