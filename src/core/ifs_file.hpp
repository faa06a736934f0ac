// ifs_file.hpp — reader and writer for Fractint's .ifs format.
//
// Format (as read here):
//   file   := ( comment | entry )*
//   entry  := NAME [ '(3D)' ] '{' row* '}'        "(3D)" may touch the name: "fern3d(3D) {"
//   row    := 7 numbers (2D: a b c d e f p)  or  13 numbers (3D: a b c d e f g h i j k l p)
//   ';' starts a comment up to the end of the line, anywhere (also inside an entry, after '{').
//   Numbers are separated by spaces, tabs, commas or newlines; a row may span lines (numbers are
//   read as a stream and grouped by 7 / 13, as Fractint does). Names are case-preserving;
//   find_entry() compares case-insensitively. Decimal numbers only (".5", "-1e-3", "+2").
//   A negative probability is accepted with a warning and treated as 0 (iterated-dynamics' hanmer.ifs
//   has one); an entry whose probabilities all are <= 0 is still read (validate() reports it).
// Errors: "line L, column C: entry 'NAME': expected a number or '}', found 'x'" — Result::column()
// is the column; IfsReadError carries the parts.
// Limits (ifs_limits.hpp), each an error with code Errc::Budget at the line where it is passed: at most
// kMaxIfsFileBytes bytes of text, kMaxIfsEntries entries, kMaxIfsMaps maps per entry. The work is linear
// in the text (duplicate names are found with a hash set of lower-cased names).
#pragma once
#include <string>
#include <string_view>
#include <vector>

#include "ifs.hpp"
#include "ifs_limits.hpp"
#include "result.hpp"

namespace tl {

struct IfsFile {
    std::vector<Ifs> entries;                            // in file order, each with its own warnings
    std::vector<Warning> warnings;                       // all entries' warnings, messages prefixed "entry 'NAME': "
};

struct IfsReadError {
    Errc code = Errc::Syntax;                            // Syntax, or Budget for a limit of ifs_limits.hpp
    int line = 0, column = 0;                            // 1-based position of the offending token
    std::string entry;                                   // entry being read ("" outside any entry)
    std::string expected;                                // "a number or '}'", "'{' after the entry name", ...
    std::string found;                                   // the offending text, or "end of file"
    std::string message() const;                         // "line 3, column 7: entry 'fern': expected ..., found ..."
};

struct IfsReadOutcome {
    bool ok = false;
    IfsFile file;                                        // valid when ok
    IfsReadError error;                                  // valid when !ok
};

IfsReadOutcome read_ifs_detailed(std::string_view text); // full parse, structured error
Result<IfsFile> read_ifs(std::string_view text);        // same; error() = IfsReadError::message(), column() and code() set
// Reads the file (error "cannot open PATH"): at most kMaxIfsFileBytes + 1 bytes are read, so a larger file
// (or an endless one such as /dev/zero) fails with the size limit without being read whole.
Result<IfsFile> read_ifs_file(const std::string& path);
// The entry with that name (case-insensitive); error lists the available names.
Result<Ifs> find_entry(const IfsFile& file, const std::string& name);

// Writer: one entry as Fractint text, numbers in shortest round-trip form (1/3 -> 0.3333333333333333),
// "(3D)" for dim 3, a comment line with the probability mode when it is not Given (the written p
// column is then the effective normalized probabilities, so Fractint draws the same thing).
std::string write_ifs_entry(const Ifs& ifs);
std::string write_ifs(const std::vector<Ifs>& entries, const std::string& header_comment = "");
std::string format_ifs_number(double v);                 // shortest round-trip decimal ("0.5", "-0.25", "1")

}  // namespace tl
