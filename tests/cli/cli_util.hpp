// cli_util.hpp — run the real `transformlab` binary and capture its exit code, stdout and stderr; read a
// good run's JSON (parse_ok) and check a refused one (expect_bad).
#pragma once
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>
#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

namespace tl::test {

struct Run { int code = -1; std::string out, err; };

// Shell-quote one argument.
inline std::string quote(const std::string& s) {
    std::string r = "'";
    for (char c : s) { if (c == '\'') r += "'\\''"; else r += c; }
    return r + "'";
}

// Run TL_BINARY with the given arguments (each quoted), in `cwd` if given.
inline Run run_cli(const std::vector<std::string>& args, const std::string& cwd = "") {
    static int counter = 0;
    const std::string base = "/tmp/tl_cli_" + std::to_string(getpid()) + "_" + std::to_string(counter++);
    std::string cmd;
    if (!cwd.empty()) cmd += "cd " + quote(cwd) + " && ";
    cmd += quote(TL_BINARY);
    for (const auto& a : args) cmd += " " + quote(a);
    cmd += " >" + base + ".out 2>" + base + ".err";
    Run r;
    int status = std::system(cmd.c_str());
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    auto slurp = [](const std::string& p) { std::ifstream f(p); std::stringstream ss; ss << f.rdbuf(); return ss.str(); };
    r.out = slurp(base + ".out");
    r.err = slurp(base + ".err");
    std::remove((base + ".out").c_str());
    std::remove((base + ".err").c_str());
    return r;
}

// A run that succeeded (exit 0, nothing on stderr) and printed JSON: that JSON (discarded when it is not).
inline nlohmann::json parse_ok(const Run& r) {
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(r.err.empty()) << r.err;
    nlohmann::json j = nlohmann::json::parse(r.out, nullptr, false);
    EXPECT_FALSE(j.is_discarded()) << r.out;
    return j;
}

// A run refused as bad input: exit 2, `part` in the message on stderr, nothing on stdout.
inline void expect_bad(const Run& r, const std::string& part) {
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_NE(r.err.find(part), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
}

}  // namespace tl::test
