// io.hpp — the tool's file reading and output checks: bounded input files, checked writes.
#pragma once
#include <cstdint>
#include <iosfwd>
#include <string>

#include "result.hpp"

namespace tl::cli {

// The text of a regular file of at most max_bytes (limits.hpp: kMaxInputBytes for worksheets, kMaxIfsInputBytes
// for .ifs files). Errors give the reason only — a folder, a device/pipe, a file above the limit, or the system's
// error when it cannot be opened or read — and the caller names the file ("PATH: reason", "PATH:1: reason").
Result<std::string> read_input_file(const std::string& path, std::uintmax_t max_bytes);

// Flushes stdout (std::cout and C stdio) and reports a failed write on stderr ("error: cannot write to
// standard output: No space left on device"); false when anything written to stdout was lost.
bool flush_stdout();

}  // namespace tl::cli
