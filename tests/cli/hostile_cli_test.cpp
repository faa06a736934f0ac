// hostile_cli_test.cpp — the native tool on hostile input: devices, folders, FIFOs and oversized files as
// FILE; outputs that cannot be written (/dev/full); every numeric option of render, ifs-info, points, bench
// and validate with -1, 0, nan, inf, 1e308 and huge integers; limits (src/cli/limits.hpp); NaN/inf never
// printed; validate linear in the number of steps.
#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>
#include <sys/stat.h>

#include "cli_util.hpp"

namespace t_hostile_cli_test {  // this file's own names: the test programs are unity builds (tests/CMakeLists.txt)

using tl::test::quote;
using tl::test::run_cli;
using CliRun = tl::test::Run;
namespace fs = std::filesystem;

namespace {
const std::string kLib = std::string(TL_SOURCE_DIR) + "/worksheets/ifs/classic.ifs";

// A fresh temp folder for this test process.
std::string tmp_dir() {
    static const std::string d = [] {
        std::string p = "/tmp/tl_hostile_" + std::to_string(getpid());
        fs::create_directories(p);
        return p;
    }();
    return d;
}
std::string tmp(const std::string& name) { return tmp_dir() + "/" + name; }
std::string write_tmp(const std::string& name, const std::string& text) {
    const std::string p = tmp(name);
    std::ofstream(p) << text;
    return p;
}
std::string joined(const std::vector<std::string>& a) {
    std::string s;
    for (const auto& x : a) s += x + " ";
    return s;
}
// "nan" / "inf" as a word of their own, in any case.
bool names_nan_or_inf(std::string s) {
    for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
    auto word_at = [&](size_t p, size_t n) {
        return (p == 0 || !std::isalpha(static_cast<unsigned char>(s[p - 1]))) &&
               (p + n >= s.size() || !std::isalpha(static_cast<unsigned char>(s[p + n])));
    };
    for (const char* w : {"nan", "inf", "-nan", "infinity"})
        for (size_t p = s.find(w); p != std::string::npos; p = s.find(w, p + 1))
            if (word_at(p, std::strlen(w))) return true;
    return false;
}
// Runs the tool with stdout sent to `out_path` (e.g. /dev/full); stderr captured.
CliRun run_stdout_to(const std::vector<std::string>& args, const std::string& out_path) {
    const std::string err = tmp("stderr.txt");
    std::string cmd = quote(TL_BINARY);
    for (const auto& a : args) cmd += " " + quote(a);
    cmd += " >" + quote(out_path) + " 2>" + quote(err);
    CliRun r;
    const int status = std::system(cmd.c_str());
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    std::ifstream f(err);
    std::stringstream ss;
    ss << f.rdbuf();
    r.err = ss.str();
    return r;
}
double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

// ---- 1. files ---------------------------------------------------------------------------------------------
TEST(HostileCli, DevicesAsFileAreRefusedWithoutReading) {
    for (const char* dev : {"/dev/zero", "/dev/urandom"}) {
        const std::vector<std::vector<std::string>> cmds = {{"render", dev, "--out", tmp("d.png")},
                                                            {"ifs-info", dev},
                                                            {"points", dev},
                                                            {"validate", dev}};
        for (const auto& args : cmds) {
            const auto t0 = std::chrono::steady_clock::now();
            const CliRun r = run_cli(args);
            EXPECT_LT(seconds_since(t0), 10.0) << joined(args);   // unbounded, it read 2.1 GB in 20 s
            EXPECT_EQ(r.code, 2) << joined(args) << r.err;
            // the file is named once, where the tool says it: "PATH: reason" or validate's "PATH:1: reason"
            const std::string named = std::string(dev) + (args[0] == "validate" ? ":1: " : ": ") + "not a regular file";
            EXPECT_NE(r.err.find(named), std::string::npos) << r.err;
            EXPECT_EQ(r.err.find(dev, r.err.find(dev) + 1), std::string::npos) << "the path is repeated: " << r.err;
            EXPECT_TRUE(r.out.empty() || args[0] == "validate") << r.out;
        }
    }
}

TEST(HostileCli, FolderAsFileIsAnError) {
    fs::create_directories(tmp("folder.ifs"));
    for (const auto& args : std::vector<std::vector<std::string>>{
             {"render", tmp("folder.ifs"), "--out", tmp("f.png")}, {"ifs-info", tmp("folder.ifs")}, {"points", tmp("folder.ifs")}}) {
        const CliRun r = run_cli(args);
        EXPECT_EQ(r.code, 2) << joined(args) << r.out;   // it said "0 entries" and exit 0
        EXPECT_NE(r.err.find(tmp("folder.ifs") + ": is a folder, not a file"), std::string::npos) << r.err;
        EXPECT_EQ(r.out.find("entries"), std::string::npos) << r.out;
    }
}

TEST(HostileCli, FifoAsFileDoesNotHang) {
    const std::string fifo = tmp("pipe.ifs");
    ::unlink(fifo.c_str());
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    for (const auto& args : std::vector<std::vector<std::string>>{{"ifs-info", fifo}, {"validate", fifo}}) {
        const auto t0 = std::chrono::steady_clock::now();
        const CliRun r = run_cli(args);
        EXPECT_LT(seconds_since(t0), 10.0);
        EXPECT_EQ(r.code, 2) << r.err;
        EXPECT_NE(r.err.find("not a regular file"), std::string::npos) << r.err;
    }
}

TEST(HostileCli, FileAboveTheInputLimitIsRefused) {
    // sparse files one byte above the limits: 4 MiB for .ifs (the core reader's kMaxIfsFileBytes, the same as
    // the page's), 16 MiB for worksheets (kMaxInputBytes): refused from their size, never read
    const std::string big = tmp("big.ifs"), bigws = tmp("big.json");
    std::ofstream(big).close();
    fs::resize_file(big, (4u << 20) + 1);
    std::ofstream(bigws).close();
    fs::resize_file(bigws, (16u << 20) + 1);
    for (const auto& args : std::vector<std::vector<std::string>>{
             {"ifs-info", big}, {"render", big, "--out", tmp("b.png")}, {"points", big}}) {
        const CliRun r = run_cli(args);
        EXPECT_EQ(r.code, 2) << joined(args);
        EXPECT_NE(r.err.find("4194305 bytes, more than the 4 MiB an input file may have"), std::string::npos) << r.err;
    }
    const CliRun ws = run_cli({"validate", bigws});
    EXPECT_EQ(ws.code, 2);
    EXPECT_NE(ws.err.find("16777217 bytes, more than the 16 MiB an input file may have"), std::string::npos) << ws.err;
    // at the limit: read and parsed (a comment-only file has no entries)
    std::ofstream(big, std::ios::trunc) << "; " << std::string((4u << 20) - 3, 'x') << "\n";
    ASSERT_EQ(fs::file_size(big), 4u << 20);
    const CliRun r = run_cli({"ifs-info", big});
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("0 entries"), std::string::npos) << r.out;
}

// ---- 3. writes are checked ------------------------------------------------------------------------------
TEST(HostileCli, UnwritableOutputsExit1WithPathAndReason) {
    const CliRun full = run_cli({"render", kLib, "--out", "/dev/full", "--size", "32", "--points", "1000"});
    EXPECT_EQ(full.code, 1) << full.err;   // it exited 0
    EXPECT_NE(full.err.find("cannot write /dev/full: No space left on device"), std::string::npos) << full.err;
    EXPECT_TRUE(full.out.empty()) << full.out;
    fs::create_directories(tmp("outdir"));
    const CliRun dir = run_cli({"render", kLib, "--out", tmp("outdir"), "--size", "32", "--points", "1000"});
    EXPECT_EQ(dir.code, 1);
    EXPECT_NE(dir.err.find("cannot write " + tmp("outdir") + ": Is a directory"), std::string::npos) << dir.err;
    const CliRun none = run_cli({"render", kLib, "--out", tmp("no/such/folder.png"), "--size", "32", "--points", "1000"});
    EXPECT_EQ(none.code, 1);
    EXPECT_NE(none.err.find("No such file or directory"), std::string::npos) << none.err;
    // standard output on a full device: every subcommand notices
    for (const auto& args : std::vector<std::vector<std::string>>{{"eval", "S(2)"},
                                                                 {"ifs-info", kLib},
                                                                 {"points", kLib, "--n", "1000"},
                                                                 {"validate", std::string(TL_SOURCE_DIR) + "/worksheets"}}) {
        const CliRun r = run_stdout_to(args, "/dev/full");
        EXPECT_EQ(r.code, 1) << joined(args) << r.err;
        EXPECT_NE(r.err.find("cannot write to standard output: No space left on device"), std::string::npos) << r.err;
    }
}

// ---- 4. + 5. numeric options: the sweep ------------------------------------------------------------------
TEST(HostileCli, EveryNumericOptionRefusesExtremeValuesByName) {
    struct Opt { std::vector<std::string> base; std::string name; };
    const std::vector<std::string> render = {"render", kLib, "--out", tmp("s.png"), "--size", "16", "--points", "2000"};
    auto with = [](std::vector<std::string> v, std::initializer_list<const char*> more) {
        for (const char* m : more) v.push_back(m);
        return v;
    };
    const std::vector<std::string> points = {"points", kLib, "--n", "5"}, engine = {"points", kLib, "--n", "1000", "--engine"};
    const std::vector<std::string> bench = {"bench", "--points", "100000", "--reps", "1"};
    const std::vector<Opt> opts = {
        {render, "--size"}, {render, "--points"}, {render, "--seed"}, {render, "--burn-in"}, {render, "--walkers"},
        {render, "--deterministic"}, {render, "--gamma"}, {render, "--brightness"}, {render, "--yaw"}, {render, "--pitch"},
        {with(render, {"--adaptive"}), "--piece-size"}, {with(render, {"--adaptive"}), "--max-pieces"},
        {points, "--n"}, {points, "--seed"}, {points, "--burn-in"}, {engine, "--walkers"}, {engine, "--histogram"},
        {bench, "--points"}, {bench, "--reps"}, {bench, "--walkers"},
        {{"validate", std::string(TL_SOURCE_DIR) + "/worksheets/composition.json"}, "--variants"},
    };
    // the base command without the swept option (an option given twice is another error)
    auto without = [](std::vector<std::string> v, const std::string& name) {
        for (size_t k = 0; k + 1 < v.size(); ++k)
            if (v[k] == name) { v.erase(v.begin() + long(k), v.begin() + long(k) + 2); break; }
        return v;
    };
    // always out of range or not a number, whatever the option
    const std::vector<std::string> never = {"nan", "-nan", "inf", "-inf", "1e308", "-1e308", "18446744073709551616",
                                            "99999999999999999999999", "abc", ""};
    // sometimes valid (--seed 0, --yaw -1): then an ordinary answer, else refused by name
    const std::vector<std::string> maybe = {"-1", "0", "18446744073709551615", "1.5", "1e3"};
    int refused = 0, runs = 0;
    for (const Opt& o : opts) {
        for (const auto& set : {never, maybe}) {
            for (const auto& v : set) {
                auto args = without(o.base, o.name);
                args.push_back(o.name + "=" + v);   // "--gamma=-inf": a value, never read as an option
                const CliRun r = run_cli(args);
                ++runs;
                const std::string where = joined(args);
                ASSERT_TRUE(r.code == 0 || r.code == 1 || r.code == 2) << where << " (a signal?) " << r.code << r.err;
                EXPECT_FALSE(names_nan_or_inf(r.out)) << where << r.out;
                EXPECT_FALSE(names_nan_or_inf(r.err)) << where << r.err;
                if (&set == &never) EXPECT_EQ(r.code, 2) << where << r.out;
                if (r.code != 0) {
                    ++refused;
                    EXPECT_NE(r.err.find(o.name), std::string::npos) << where << r.err;
                }
            }
        }
    }
    EXPECT_GT(refused, runs * 2 / 3);
}

TEST(HostileCli, IssueExamplesAndLimits) {
    struct Bad { std::vector<std::string> args; std::string says; };
    const std::string out = tmp("l.png");
    for (const Bad& b : std::vector<Bad>{
             {{"render", kLib, "--out", out, "--points", "-1"}, "--points: must be a whole number from 1 to 1000000000, not -1"},
             {{"render", kLib, "--out", out, "--deterministic", "-1"}, "--deterministic: must be a whole number from 0 to 64"},
             {{"render", kLib, "--out", out, "--gamma", "0"}, "--gamma: must be a finite number from 0.1 to 10, not 0"},
             {{"render", kLib, "--out", out, "--gamma", "-1"}, "--gamma: must be a finite number from 0.1 to 10"},
             {{"render", kLib, "--out", out, "--brightness", "nan"}, "--brightness: must be a finite number greater than 0"},
             {{"render", kLib, "--out", out, "--seed", "-1"}, "--seed: must be a whole number from 0 to 18446744073709551615"},
             {{"render", kLib, "--out", out, "--size", "16384"}, "--size: must be a whole number from 1 to 4096, not 16384"},
             {{"render", kLib, "--out", out, "--adaptive", "--max-pieces", "1000000000"},
              "--max-pieces: must be a whole number from 1 to 5000000"},
             {{"bench", "--walkers", "0"}, "--walkers: must be a whole number from 1 to 64, not 0"},
             {{"bench", "--points", "2000000000", "--reps", "2"}, "--points x --reps: at most 2000000000 points"},
             {{"validate", "--variants", "0"}, "--variants: must be a whole number from 1 to 200, not 0"}}) {
        const auto t0 = std::chrono::steady_clock::now();
        const CliRun r = run_cli(b.args);
        EXPECT_LT(seconds_since(t0), 10.0) << joined(b.args);
        EXPECT_EQ(r.code, 2) << joined(b.args);
        EXPECT_NE(r.err.find(b.says), std::string::npos) << joined(b.args) << "\n" << r.err;
        EXPECT_EQ(r.err.find("--points must be"), std::string::npos) << r.err;   // bench --walkers 0 blamed --points
    }
    // the limits are in --help
    const CliRun help = run_cli({"render", "--help"});
    EXPECT_NE(help.out.find("[1..4096]"), std::string::npos) << help.out;
    EXPECT_NE(help.out.find("16.8 Mpx"), std::string::npos) << help.out;
    EXPECT_NE(help.out.find("[1..5000000]"), std::string::npos) << help.out;
    // exponent form of a whole number, and the largest size, are fine
    const CliRun e = run_cli({"render", kLib, "--out", out, "--size", "4096", "--points", "1e4"});
    EXPECT_EQ(e.code, 0) << e.err;
    EXPECT_NE(e.out.find("4096x4096"), std::string::npos) << e.out;
}

// ---- 3. NaN/inf never printed; ifs-info exit codes ---------------------------------------------------------
TEST(HostileCli, IfsInfoSaysWhatOverflowsAndExits2OnErrors) {
    const std::string f = write_tmp("over.ifs", "big { 1e308 0 0 1e308 0 0 .5\n 0.5 0 0 0.5 1 0 .5 }\n");
    for (bool js : {false, true}) {
        std::vector<std::string> args = {"ifs-info", f};
        if (js) args.push_back("--json");
        const CliRun r = run_cli(args);
        EXPECT_TRUE(r.code == 0 || r.code == 2) << r.err;
        EXPECT_FALSE(names_nan_or_inf(r.out)) << r.out;   // it printed "contraction nan"
        EXPECT_FALSE(names_nan_or_inf(r.err)) << r.err;
        // the core computes the factor without overflow and refuses the IFS: it stretches on average
        if (!js) EXPECT_NE(r.out.find("contraction 1e308"), std::string::npos) << r.out;
        EXPECT_EQ(r.code, 2) << r.out;
    }
    const std::string z = write_tmp("zero.ifs", "z { .5 0 0 .5 0 0 0 .5 0 0 .5 1 0 0 }\nok { .5 0 0 .5 0 0 1 }\n");
    for (bool js : {false, true}) {
        std::vector<std::string> args = {"ifs-info", z};
        if (js) args.push_back("--json");
        const CliRun r = run_cli(args);
        EXPECT_EQ(r.code, 2) << r.out;   // it exited 0 after "error: probabilities sum to 0"
        EXPECT_NE(r.err.find(z + ": 1 of 2 entries have errors"), std::string::npos) << r.err;
        if (!js) EXPECT_NE(r.out.find("error: probabilities sum to 0"), std::string::npos) << r.out;
    }
    EXPECT_EQ(run_cli({"ifs-info", kLib}).code, 0);
}

TEST(HostileCli, ApplyNamesTheCoordinateThatOverflowed) {
    const CliRun both = run_cli({"apply", "S(10)", "1e308", "1e308"});
    EXPECT_EQ(both.code, 2);
    EXPECT_NE(both.err.find("the image's x and y coordinates are beyond double precision"), std::string::npos) << both.err;
    EXPECT_TRUE(both.out.empty()) << both.out;   // it printed "(inf, inf)"
    const CliRun y = run_cli({"apply", "S(1, 10)", "1", "1e308"});
    EXPECT_EQ(y.code, 2);
    EXPECT_NE(y.err.find("the image's y coordinate is beyond double precision"), std::string::npos) << y.err;
    const CliRun det = run_cli({"eval", "[1e308 1e308 0; -1e308 1e308 0; 0 0 1]"});
    EXPECT_EQ(det.code, 0) << det.err;
    EXPECT_FALSE(names_nan_or_inf(det.out)) << det.out;
    EXPECT_NE(det.out.find("det:       too large for double precision"), std::string::npos) << det.out;
}

// ---- 2. validate is linear in the number of steps -----------------------------------------------------------
TEST(HostileCli, ValidateOfAThousandStepsIsQuick) {
    std::ifstream in(std::string(TL_SOURCE_DIR) + "/worksheets/composition.json");
    nlohmann::json ws = nlohmann::json::parse(in);
    nlohmann::json steps = nlohmann::json::array();
    for (int k = 0; k < 1000; ++k)
        for (const auto& s : ws["steps"])
            if (s["kind"] != "explore" && steps.size() < 1000) {
                nlohmann::json t = s;
                t["id"] = s["id"].get<std::string>() + std::to_string(steps.size());
                steps.push_back(t);
            }
    ws["steps"] = steps;
    const std::string f = write_tmp("many.json", ws.dump(2));
    const auto t0 = std::chrono::steady_clock::now();
    const CliRun r = run_cli({"validate", "--variants", "1", f});
    const double s = seconds_since(t0);
    EXPECT_EQ(r.code, 0) << r.err.substr(0, 2000);
    EXPECT_NE(r.out.find("1000 steps"), std::string::npos) << r.out;
    // quadratic, 800 steps took 50 s on the shared 2-core machine; linear, 1600 take about 1 s
    EXPECT_LT(s, 20.0);
}
}  // namespace t_hostile_cli_test
