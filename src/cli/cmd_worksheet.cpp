// cmd_worksheet.cpp — `transformlab validate [PATH...]`: the worksheet authoring validator.
//
// PATHs are worksheet files or folders (their *.json files, not recursive); default: worksheets/.
// Every file is schema-checked, then every variant 1..N is generated, every answer evaluated, the
// reference answer run through the checker (it must pass) and each listed mistake (it must be
// diagnosed as itself). A folder's index.json (the player's list of worksheets) must list exactly
// the worksheets in that folder; a 3D sheet's entry says "space": "3d" and its "steps" (the list shows
// a 3D sheet from its entry, without loading the 3D module). Problems print as `file:line: message` on stderr; exit 2 if any.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "worksheet/api.hpp"
#include "commands.hpp"
#include "io.hpp"
#include "limits.hpp"
#include "options.hpp"
#include "worksheet/validate.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// A regular file of at most kMaxInputBytes (limits.hpp); `why` says what went wrong otherwise.
bool read_file(const fs::path& p, std::string& out, std::string& why) {
    auto r = tl::cli::read_input_file(p.string(), tl::cli::kMaxInputBytes);
    if (!r) { why = r.error(); return false; }
    out = std::move(r.value());
    return true;
}

struct Counts { int files = 0, problems = 0; };

void report(const std::string& file, int line, const std::string& msg, Counts& c) {
    std::cerr << file << ":" << (line > 0 ? line : 1) << ": " << msg << "\n";
    ++c.problems;
}

// What index.json is checked against: a loaded sheet's id, title, space and number of steps.
struct Listed {
    std::string id, title;
    bool space3d = false;
    std::size_t steps = 0;
};

// Validates one worksheet file; returns its id, title, space and steps (empty id when it did not load).
Listed validate_file(const fs::path& p, int variants, bool quiet, Counts& c, json& summary) {
    std::string text, file = p.generic_string();
    ++c.files;
    std::string why;
    if (!read_file(p, text, why)) { report(file, 1, why, c); return {}; }
    tl::ws::Loaded l = tl::ws::load_worksheet(text);
    std::vector<tl::ws::Problem> problems = l.problems;
    if (l.ok()) problems = tl::ws::validate_worksheet(l.ws, text, variants);
    for (const auto& pr : problems) report(file, pr.line, tl::ws::problem_text(pr), c);
    json entry = {{"file", file}, {"ok", problems.empty()}, {"problems", problems.size()}};
    if (l.ok()) {
        entry["id"] = l.ws.id;
        entry["steps"] = l.ws.steps.size();
        int mistakes = 0;
        for (const auto& s : l.ws.steps) mistakes += static_cast<int>(s.mistakes.size());
        entry["mistakes"] = mistakes;
        if (problems.empty() && !quiet)
            std::cout << "ok  " << file << "  (" << l.ws.id << ": " << l.ws.steps.size() << " steps, " << mistakes
                      << " listed mistakes, " << variants << " variants)\n";
    }
    summary["files"].push_back(entry);
    if (!l.ok()) return {};
    // the sheet's own top-level "space" (the loader has checked it is "2d" or "3d")
    json doc = json::parse(text, nullptr, false);
    const bool s3 = doc.is_object() && doc.contains("space") && doc["space"] == "3d";
    return {l.ws.id, l.ws.title, s3, l.ws.steps.size()};
}

// index.json: {"worksheets": [{"id": …, "file": "composition.json", "title": …}, …]} must list exactly
// the worksheets of its folder, with matching ids and titles; "space" (when given, and always for a 3D
// sheet) and "steps" (when given, and always for a 3D sheet) match the sheet.
void validate_index(const fs::path& index, const std::map<std::string, Listed>& found, Counts& c) {
    std::string text, file = index.generic_string();
    std::string why;
    if (!read_file(index, text, why)) { report(file, 1, why, c); return; }
    json doc = json::parse(text, nullptr, false);
    if (doc.is_discarded() || !doc.is_object() || !doc.contains("worksheets") || !doc["worksheets"].is_array()) {
        report(file, 1, "index.json must be {\"worksheets\": [{\"id\": …, \"file\": …, \"title\": …}, …]}", c);
        return;
    }
    std::set<std::string> listed;
    const json& list = doc["worksheets"];
    for (std::size_t k = 0; k < list.size(); ++k) {
        int line = tl::ws::line_of(text, "/worksheets/" + std::to_string(k));
        const json& e = list[k];
        if (!e.is_object() || !e.contains("file") || !e["file"].is_string() || !e.contains("id") || !e["id"].is_string()) {
            report(file, line, "worksheets[" + std::to_string(k) + "]: needs \"id\" and \"file\" strings", c);
            continue;
        }
        std::string f = e["file"].get<std::string>(), id = e["id"].get<std::string>();
        listed.insert(f);
        auto it = found.find(f);
        if (it == found.end()) { report(file, line, "lists \"" + f + "\", which is not a valid worksheet in this folder", c); continue; }
        const Listed& ws = it->second;
        if (ws.id != id) report(file, line, "\"" + f + "\" has id \"" + ws.id + "\", not \"" + id + "\"", c);
        if (e.contains("title") && e["title"].is_string() && e["title"].get<std::string>() != ws.title)
            report(file, line, "the title of \"" + f + "\" is \"" + ws.title + "\"", c);
        const std::string space = ws.space3d ? "3d" : "2d";
        if (e.contains("space") ? !(e["space"].is_string() && e["space"].get<std::string>() == space) : ws.space3d)
            report(file, line, "\"" + f + "\" is a " + space + " worksheet: its entry needs \"space\": \"" + space +
                                   "\" (the list reads it there to know which module checks it)", c);
        const bool steps_ok = e.contains("steps") && e["steps"].is_number_unsigned() && e["steps"].get<std::size_t>() == ws.steps;
        if ((e.contains("steps") || ws.space3d) && !steps_ok)
            report(file, line, "\"" + f + "\" has " + std::to_string(ws.steps) + " steps: its entry needs \"steps\": " +
                                   std::to_string(ws.steps), c);
    }
    for (const auto& kv : found)
        if (!listed.count(kv.first)) report(file, 1, "does not list \"" + kv.first + "\"", c);
}

}  // namespace

void tl::cli::register_worksheet_commands(CLI::App& app) {
    auto* cmd = app.add_subcommand("validate", "Check worksheet files: schema, answers, reference and mistakes, several variants");
    static std::vector<std::string> paths;
    static int variants = 6;
    static bool json_out = false, quiet = false;
    cmd->add_option("PATH", paths, "worksheet files or folders (default: worksheets/)");
    tl::cli::add_whole(cmd, "--variants", variants, 1, 200, "variants to check per worksheet (1 = the lecture's numbers; default 6)");
    cmd->add_flag("--json", json_out, "print a JSON summary on stdout");
    cmd->add_flag("-q,--quiet", quiet, "print only problems");
    cmd->callback([]() {
        std::vector<std::string> ps = paths.empty() ? std::vector<std::string>{"worksheets"} : paths;
        Counts c;
        json summary = {{"files", json::array()}};
        for (const auto& p : ps) {
            std::error_code ec;
            fs::path path(p);
            if (fs::is_directory(path, ec)) {
                std::vector<fs::path> files;
                for (const auto& e : fs::directory_iterator(path, ec))
                    if (e.is_regular_file() && e.path().extension() == ".json") files.push_back(e.path());
                std::sort(files.begin(), files.end());
                std::map<std::string, Listed> found;
                fs::path index;
                for (const auto& f : files) {
                    if (f.filename() == "index.json") { index = f; continue; }
                    Listed ws = validate_file(f, variants, quiet || json_out, c, summary);
                    if (!ws.id.empty()) found[f.filename().string()] = ws;
                }
                if (files.empty() || (files.size() == 1 && !index.empty()))
                    report(path.generic_string(), 1, "no worksheet (*.json) in this folder", c);
                if (!index.empty()) validate_index(index, found, c);
            } else if (fs::exists(path, ec)) {   // a file, or a device/pipe that read_input_file refuses by name
                validate_file(path, variants, quiet || json_out, c, summary);
            } else {
                report(p, 1, "no such file or folder" + std::string(paths.empty() ? " (run from the repository root, or give a PATH)" : ""), c);
            }
        }
        summary["problems"] = c.problems;
        summary["ok"] = c.problems == 0;
        if (json_out) std::cout << summary.dump(2) << "\n";
        else if (!quiet) {
            if (c.problems == 0) std::cout << c.files << " worksheet file(s) valid\n";
            else std::cerr << c.problems << " problem(s) in " << c.files << " file(s)\n";
        }
        if (c.problems) tl::cli::exit_code() = tl::cli::kBadInput;
    });
}
