// ifs_file.cpp — Fractint .ifs reader (a small hand-written scanner: the format is not JSON) and writer.
// Sections: 1. scanner  2. reader  3. file/entry helpers  4. writer
#include "ifs_file.hpp"

#include "display.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <unordered_set>

namespace tl {

// ---- 1. Scanner ----------------------------------------------------------------------------------------
namespace {

struct Scanner {
    std::string_view s;
    size_t i = 0;
    int line = 1, col = 1;

    bool eof() const { return i >= s.size(); }
    char peek() const { return eof() ? '\0' : s[i]; }
    void advance() {
        if (eof()) return;
        const unsigned char c = static_cast<unsigned char>(s[i++]);
        if (c == '\n') { ++line; col = 1; }
        else if ((c & 0xC0) != 0x80) ++col;                 // count UTF-8 code points, not bytes
    }
    // Whitespace, commas (only where `commas`) and ';' comments up to the end of the line.
    void skip(bool commas) {
        while (!eof()) {
            const char c = peek();
            if (c == ';') { while (!eof() && peek() != '\n') advance(); }
            else if (c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v' || (commas && c == ','))
                advance();
            else break;
        }
    }
};

bool is_sep(char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v' || c == ',' || c == ';' ||
           c == '{' || c == '}';
}

// A plain decimal: [+-]? (digits [. digits?] | . digits) ([eE] [+-]? digits)?
bool is_decimal(const std::string& t) {
    size_t k = 0, n = t.size();
    if (k < n && (t[k] == '+' || t[k] == '-')) ++k;
    size_t digits = 0;
    while (k < n && std::isdigit(static_cast<unsigned char>(t[k]))) { ++k; ++digits; }
    if (k < n && t[k] == '.') {
        ++k;
        while (k < n && std::isdigit(static_cast<unsigned char>(t[k]))) { ++k; ++digits; }
    }
    if (digits == 0) return false;
    if (k < n && (t[k] == 'e' || t[k] == 'E')) {
        ++k;
        if (k < n && (t[k] == '+' || t[k] == '-')) ++k;
        size_t ed = 0;
        while (k < n && std::isdigit(static_cast<unsigned char>(t[k]))) { ++k; ++ed; }
        if (ed == 0) return false;
    }
    return k == n;
}

std::string show(const std::string& t) {
    if (t.size() > 40) return "'" + t.substr(0, 37) + "...'";
    return "'" + t + "'";
}

bool ends_with_3d(const std::string& name) {
    if (name.size() < 4) return false;
    std::string tail = name.substr(name.size() - 4);
    for (char& c : tail) c = char(std::toupper(static_cast<unsigned char>(c)));
    return tail == "(3D)";
}


// The text is longer than kMaxIfsFileBytes: the error at the first byte beyond the limit.
IfsReadError size_error(std::string_view text, const std::string& found) {
    Scanner at{text.substr(0, kMaxIfsFileBytes)};
    while (!at.eof()) at.advance();
    return IfsReadError{Errc::Budget, at.line, at.col, "",
                        "an .ifs text of at most " + std::to_string(kMaxIfsFileBytes) + " bytes (4 MiB, the lab's limit)", found};
}

}  // namespace

std::string IfsReadError::message() const {
    std::string m = "line " + std::to_string(line) + ", column " + std::to_string(column) + ": ";
    if (!entry.empty()) m += "entry '" + entry + "': ";
    m += "expected " + expected + ", found " + found;
    return m;
}

// ---- 2. Reader -----------------------------------------------------------------------------------------
IfsReadOutcome read_ifs_detailed(std::string_view text) {
    IfsReadOutcome out;
    Scanner sc{text};
    auto fail_code = [&](Errc code, int line, int col, const std::string& entry, const std::string& expected,
                         const std::string& found) {
        out.ok = false;
        out.file = IfsFile{};
        out.error = IfsReadError{code, line, col, entry, expected, found};
        return out;
    };
    auto fail = [&](int line, int col, const std::string& entry, const std::string& expected, const std::string& found) {
        return fail_code(Errc::Syntax, line, col, entry, expected, found);
    };
    if (text.size() > kMaxIfsFileBytes) {
        out.error = size_error(text, std::to_string(text.size()) + " bytes");
        return out;
    }
    // Optional UTF-8 byte-order mark.
    if (text.size() >= 3 && (unsigned char)text[0] == 0xEF && (unsigned char)text[1] == 0xBB && (unsigned char)text[2] == 0xBF)
        sc.i = 3;

    std::unordered_set<std::string> seen;                // lower-cased names of the entries so far
    while (true) {
        sc.skip(false);
        if (sc.eof()) break;
        // -- entry name
        const int nline = sc.line, ncol = sc.col;
        if (out.file.entries.size() >= kMaxIfsEntries)
            return fail_code(Errc::Budget, nline, ncol, "",
                             "at most " + std::to_string(kMaxIfsEntries) + " entries in one file (the lab's limit)",
                             "entry " + std::to_string(out.file.entries.size() + 1));
        if (sc.peek() == '{' || sc.peek() == '}' || sc.peek() == ',')
            return fail(nline, ncol, "", "an entry name", show(std::string(1, sc.peek())));
        std::string name;
        while (!sc.eof() && !is_sep(sc.peek())) { name += sc.peek(); sc.advance(); }
        int dim = 2;
        if (ends_with_3d(name)) {
            dim = 3;
            name = name.substr(0, name.size() - 4);
        }
        if (name.empty()) return fail(nline, ncol, "", "an entry name before '(3D)'", "'(3D)'");
        sc.skip(false);
        // "name (3D) {": the marker as a separate word
        if (dim == 2 && sc.peek() == '(') {
            const int ml = sc.line, mc = sc.col;
            std::string marker;
            while (!sc.eof() && !is_sep(sc.peek())) { marker += sc.peek(); sc.advance(); }
            if (!ends_with_3d(marker) || marker.size() != 4)
                return fail(ml, mc, name, "'{' or '(3D)' after the entry name", show(marker));
            dim = 3;
            sc.skip(false);
        }
        if (sc.peek() != '{') {
            std::string found = "end of file";
            if (!sc.eof()) {
                std::string tok;
                size_t k = sc.i;
                while (k < text.size() && !is_sep(text[k])) tok += text[k++];
                found = tok.empty() ? show(std::string(1, sc.peek())) : show(tok);
            }
            return fail(sc.line, sc.col, name, "'{' after the entry name", found);
        }
        const int open_line = sc.line;
        sc.advance();
        // -- numbers up to '}'
        const int per_row = dim == 2 ? 7 : 13;
        std::vector<double> nums;
        int row_line = 0, row_col = 0;
        while (true) {
            sc.skip(true);
            if (sc.eof())
                return fail(sc.line, sc.col, name, "a number or '}' (the entry opened on line " +
                                                       std::to_string(open_line) + " is not closed)", "end of file");
            if (sc.peek() == '}') break;
            const int tl_ = sc.line, tc = sc.col;
            if (sc.peek() == '{') return fail(tl_, tc, name, "a number or '}'", "'{'");
            std::string tok;
            while (!sc.eof() && !is_sep(sc.peek())) { tok += sc.peek(); sc.advance(); }
            if (!is_decimal(tok)) return fail(tl_, tc, name, "a number or '}'", show(tok));
            const double v = std::strtod(tok.c_str(), nullptr);
            if (!std::isfinite(v)) return fail(tl_, tc, name, "a number within the range of double", show(tok));
            if (nums.size() == kMaxIfsMaps * size_t(per_row))
                return fail_code(Errc::Budget, tl_, tc, name,
                                 "'}': at most " + std::to_string(kMaxIfsMaps) + " maps in one entry (the lab's limit)",
                                 "the start of map " + std::to_string(kMaxIfsMaps + 1));
            if (nums.size() % per_row == 0) { row_line = tl_; row_col = tc; }
            nums.push_back(v);
        }
        const int cl = sc.line, cc = sc.col;
        sc.advance();  // '}'
        const std::string shape = dim == 2 ? "7 numbers per map (a b c d e f p)"
                                           : "13 numbers per map (a b c d e f g h i j k l p)";
        if (nums.empty()) return fail(cl, cc, name, "at least one map: " + shape, "'}'");
        if (nums.size() % per_row != 0) {
            const size_t have = nums.size() % per_row;
            return fail(cl, cc, name,
                        shape + "; the map starting at line " + std::to_string(row_line) + ", column " +
                            std::to_string(row_col) + " has only " + std::to_string(have),
                        "'}'");
        }
        Ifs ifs;
        ifs.name = name;
        ifs.dim = dim;
        for (size_t r = 0; r < nums.size() / per_row; ++r) {
            const double* v = &nums[r * per_row];
            IfsMap m;
            if (dim == 2) m = IfsMap::from_2d(v[0], v[1], v[2], v[3], v[4], v[5], v[6]);
            else m = IfsMap::from_3d({v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8], v[9], v[10], v[11]}, v[12]);
            if (m.p < 0) {
                ifs.warnings.push_back({WarnCode::NegativeProbability, "map " + std::to_string(r + 1) +
                                                                           ": negative probability " + display_number(m.p) + " treated as 0"});
                m.p = 0;
            }
            ifs.maps.push_back(m);
        }
        double sum = 0;
        for (const auto& m : ifs.maps) sum += m.p;
        if (!(sum > 0))
            ifs.warnings.push_back({WarnCode::ZeroProbabilitySum, "probabilities sum to 0: use the equal or det probability mode"});
        std::string lower = name;
        for (char& c : lower) c = char(std::tolower(static_cast<unsigned char>(c)));
        if (!seen.insert(std::move(lower)).second)
            ifs.warnings.push_back({WarnCode::DuplicateEntry, "duplicate entry name (line " + std::to_string(nline) +
                                                                  "): the first one is used by name"});
        for (const auto& w : ifs.warnings) out.file.warnings.push_back({w.code, "entry '" + name + "': " + w.message});
        out.file.entries.push_back(std::move(ifs));
    }
    out.ok = true;
    return out;
}

Result<IfsFile> read_ifs(std::string_view text) {
    IfsReadOutcome o = read_ifs_detailed(text);
    if (!o.ok) return Result<IfsFile>::fail(o.error.code, o.error.message(), o.error.column);
    return std::move(o.file);
}

// ---- 3. File and entry helpers ---------------------------------------------------------------------------
Result<IfsFile> read_ifs_file(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    if (!f) return Result<IfsFile>::fail("cannot open " + path);
    // at most one byte more than the limit: enough for read_ifs to report it, never the whole of a huge file
    std::string text(kMaxIfsFileBytes + 1, '\0');
    f.read(&text[0], std::streamsize(text.size()));
    text.resize(size_t(f.gcount()));
    if (f.bad()) return Result<IfsFile>::fail("cannot read " + path);
    if (text.size() > kMaxIfsFileBytes) {
        const IfsReadError e = size_error(text, "a longer file");
        return Result<IfsFile>::fail(e.code, path + ": " + e.message(), e.column);
    }
    auto r = read_ifs(text);
    if (!r) return Result<IfsFile>::fail(r.code(), path + ": " + r.error(), r.column());
    return r;
}

Result<Ifs> find_entry(const IfsFile& file, const std::string& name) {
    auto lower = [](std::string s) {
        for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
        return s;
    };
    const std::string want = lower(name);
    for (const auto& e : file.entries)
        if (lower(e.name) == want) return e;
    std::string names;
    for (const auto& e : file.entries) names += (names.empty() ? "" : ", ") + e.name;
    return Result<Ifs>::fail("no entry named '" + name + "'; entries: " + (names.empty() ? "(none)" : names));
}

// ---- 4. Writer ---------------------------------------------------------------------------------------------
std::string format_ifs_number(double v) {
    if (v == 0 || !std::isfinite(v)) return "0";
    char buf[64];
    for (int prec = 1; prec <= 17; ++prec) {
        std::snprintf(buf, sizeof buf, "%.*g", prec, v);
        if (std::strtod(buf, nullptr) == v) break;
    }
    return buf;
}

std::string write_ifs_entry(const Ifs& ifs) {
    std::string name;
    for (char c : ifs.name) name += is_sep(c) ? '_' : c;
    if (name.empty()) name = "unnamed";
    std::string out = name + (ifs.dim == 3 ? "(3D)" : "") + " {";
    std::vector<double> p;
    for (const auto& m : ifs.maps) p.push_back(m.p);
    if (ifs.mode != ProbMode::Given) {
        auto eff = probabilities(ifs);
        if (eff) p = eff.value();
        out += "  ; probabilities: " + prob_mode_name(ifs.mode) + " mode (written as the effective values)";
    }
    out += "\n";
    for (size_t i = 0; i < ifs.maps.size(); ++i) {
        const auto& m = ifs.maps[i];
        std::vector<double> v;
        if (ifs.dim == 2) v = {m.m[0], m.m[1], m.m[3], m.m[4], m.t[0], m.t[1], p[i]};
        else v = {m.m[0], m.m[1], m.m[2], m.m[3], m.m[4], m.m[5], m.m[6], m.m[7], m.m[8], m.t[0], m.t[1], m.t[2], p[i]};
        out += "  ";
        for (size_t k = 0; k < v.size(); ++k) out += (k ? " " : "") + format_ifs_number(v[k]);
        out += "\n";
    }
    out += "}\n";
    return out;
}

std::string write_ifs(const std::vector<Ifs>& entries, const std::string& header_comment) {
    std::string out;
    if (!header_comment.empty()) {
        std::istringstream in(header_comment);
        std::string line;
        while (std::getline(in, line)) out += "; " + line + "\n";
        out += "\n";
    }
    for (size_t i = 0; i < entries.size(); ++i) out += (i ? "\n" : "") + write_ifs_entry(entries[i]);
    return out;
}

}  // namespace tl
