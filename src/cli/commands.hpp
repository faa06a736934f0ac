// commands.hpp — each group of subcommands registers itself on the CLI11 app.
// Exit codes for every subcommand: 0 success, 2 bad input or usage (message on stderr naming the problem: the
// option and its range, the file, line and column), 1 an error of the system (an output that cannot be written:
// the path and the system's error). Never a signal: the limits (limits.hpp) bound memory and time.
#pragma once
#include <CLI/CLI.hpp>

namespace tl::cli {

constexpr int kBadInput = 2;
constexpr int kError = 1;

void register_transform_commands(CLI::App& app);   // eval, invert, apply, classify, solve   (cmd_transform.cpp)
void register_ifs_commands(CLI::App& app);         // render, ifs-info, bench                (cmd_ifs.cpp)
void register_worksheet_commands(CLI::App& app);   // validate                               (cmd_worksheet.cpp)
void register_rotation_commands(CLI::App& app);    // rotation                               (cmd_rotation.cpp)
void register_viewing_commands(CLI::App& app);     // unproject, vanish                      (cmd_viewing.cpp)

// Set by a subcommand's callback; main returns it.
int& exit_code();

}  // namespace tl::cli
