// main.cpp — the native `transformlab` tool: subcommands are registered by the cmd_*.cpp files.
#include <iostream>

#include "commands.hpp"
#include "io.hpp"
#include "worksheet/space3d.hpp"

int& tl::cli::exit_code() {
    static int code = 0;
    return code;
}

int main(int argc, char** argv) {
    tl::ws::install_3d();   // the 3D worksheet engine ("space": "3d" sheets)
    CLI::App app{"transformlab — 2D/3D transforms, IFS fractals and worksheets (native tool)"};
    app.require_subcommand(1);
    tl::cli::register_transform_commands(app);
    tl::cli::register_ifs_commands(app);
    tl::cli::register_worksheet_commands(app);
    tl::cli::register_rotation_commands(app);
    tl::cli::register_viewing_commands(app);
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        app.exit(e);
        return tl::cli::kBadInput;
    }
    // every subcommand prints to stdout: a lost write (a full disk, /dev/full, a closed pipe) is an error
    if (!tl::cli::flush_stdout() && tl::cli::exit_code() == 0) return tl::cli::kError;
    return tl::cli::exit_code();
}
