// validate_cli_test.cpp — `transformlab validate`: the shipped worksheets pass (default folder when run
// from the repository root), every deliberately broken file fails with exit 2 and `file:line: message`.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli_util.hpp"

namespace t_validate_cli_test {  // this file's own names: the test programs are unity builds (tests/CMakeLists.txt)

namespace fs = std::filesystem;
using tl::test::run_cli;

namespace {
const std::string kSrc = TL_SOURCE_DIR;
std::string slurp(const fs::path& p) {
    std::ifstream f(p);
    std::stringstream ss;
    ss << f.rdbuf();
    return ss.str();
}
}  // namespace

TEST(ValidateCli, ShippedWorksheetsPassByDefault) {
    auto r = run_cli({"validate"}, kSrc);  // default: worksheets/ from the repository root
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.err, "");
    // every worksheet file of the folder (index.json is the list, not a worksheet) is counted as valid
    std::size_t sheets = 0;
    for (const auto& e : fs::directory_iterator(kSrc + "/worksheets"))
        if (e.path().extension() == ".json" && e.path().filename() != "index.json") ++sheets;
    EXPECT_GE(sheets, 11u);
    EXPECT_NE(r.out.find(std::to_string(sheets) + " worksheet file(s) valid"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("ok  worksheets/composition.json"), std::string::npos) << r.out;
}

TEST(ValidateCli, FilesAndFoldersAndJson) {
    auto r = run_cli({"validate", "--json", "--variants", "3", kSrc + "/worksheets/composition.json", kSrc + "/worksheets/ifs.json"});
    EXPECT_EQ(r.code, 0) << r.err;
    auto j = nlohmann::json::parse(r.out, nullptr, false);
    ASSERT_FALSE(j.is_discarded()) << r.out;
    EXPECT_TRUE(j["ok"].get<bool>());
    ASSERT_EQ(j["files"].size(), 2u);
    EXPECT_EQ(j["files"][0]["id"], "composition");
    EXPECT_GT(j["files"][0]["mistakes"].get<int>(), 5);
}

TEST(ValidateCli, EveryBrokenFileFailsWithFileAndLine) {
    int checked = 0;
    for (const auto& e : fs::directory_iterator(kSrc + "/tests/worksheets-bad")) {
        if (e.path().extension() != ".json") continue;
        fs::path expect = e.path();
        expect.replace_extension(".expect");
        auto r = run_cli({"validate", e.path().string()});
        EXPECT_EQ(r.code, 2) << e.path();
        std::istringstream lines(slurp(expect));
        std::string want;
        while (std::getline(lines, want)) {
            if (want.empty()) continue;
            auto colon = want.find(": ");
            std::string prefix = e.path().string() + ":" + want.substr(0, colon) + ": ";
            // the expected line starts with file:line: and carries the message part
            bool found = false;
            std::istringstream err(r.err);
            std::string line;
            while (std::getline(err, line))
                found = found || (line.rfind(prefix, 0) == 0 && line.find(want.substr(colon + 2)) != std::string::npos);
            EXPECT_TRUE(found) << "expected \"" << prefix << "…" << want.substr(colon + 2) << "\" in:\n" << r.err;
        }
        ++checked;
    }
    EXPECT_GE(checked, 12);
}

TEST(ValidateCli, BrokenFolderExitsTwo) {
    auto r = run_cli({"validate", "tests/worksheets-bad"}, kSrc);
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("tests/worksheets-bad/syntax.json:5: invalid JSON"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("problem(s) in"), std::string::npos);
}

TEST(ValidateCli, MissingPathAndIndexMismatch) {
    auto r = run_cli({"validate", "/nonexistent/worksheets"});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("/nonexistent/worksheets:1: no such file or folder"), std::string::npos) << r.err;
    // an index.json that forgets a worksheet
    fs::path dir = fs::temp_directory_path() / ("tl_validate_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    fs::copy_file(kSrc + "/worksheets/composition.json", dir / "composition.json", fs::copy_options::overwrite_existing);
    fs::copy_file(kSrc + "/worksheets/ifs.json", dir / "ifs.json", fs::copy_options::overwrite_existing);
    std::ofstream(dir / "index.json") << "{\"worksheets\": [\n  {\"id\": \"composition\", \"file\": \"composition.json\"}\n]}\n";
    auto m = run_cli({"validate", "--variants", "2", dir.string()});
    EXPECT_EQ(m.code, 2);
    EXPECT_NE(m.err.find("index.json:1: does not list \"ifs.json\""), std::string::npos) << m.err;
    fs::remove_all(dir);
}

// The list shows a 3D sheet from its index.json entry (without the 3D module): the entry must say
// "space": "3d" and the sheet's number of steps; a 2D entry's "steps", when given, must be right too.
TEST(ValidateCli, IndexEntriesSayTheSpaceAndStepsOfTheirSheet) {
    fs::path dir = fs::temp_directory_path() / ("tl_validate_space_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    fs::copy_file(kSrc + "/worksheets/composition.json", dir / "composition.json", fs::copy_options::overwrite_existing);
    const std::string turns_sheet =
        "{\n  \"id\": \"turns\",\n  \"space\": \"3d\",\n  \"title\": \"Turns\",\n  \"section\": \"test\",\n"
           "  \"steps\": [\n    {\n      \"kind\": \"choice\",\n      \"title\": \"Which\",\n      \"prompt\": \"Pick a.\",\n"
           "      \"options\": [{\"id\": \"a\", \"label\": \"a\"}, {\"id\": \"b\", \"label\": \"b\"}],\n"
           "      \"answer\": {\"correct\": [\"a\"]}\n    }\n  ]\n}\n";
    const auto index = [&](const std::string& turns, const std::string& comp) {
        std::ofstream(dir / "index.json") << "{\"worksheets\": [\n  {\"id\": \"composition\", \"file\": \"composition.json\"" << comp
                                          << "},\n  {\"id\": \"turns\", \"file\": \"turns.json\"" << turns << "}\n]}\n";
        return run_cli({"validate", "--variants", "1", dir.string()});
    };
    // a 2D entry: "space" and "steps" are optional, and checked when given (needs no 3D engine)
    const auto index2d = [&](const std::string& comp) {
        std::ofstream(dir / "index.json") << "{\"worksheets\": [\n  {\"id\": \"composition\", \"file\": \"composition.json\"" << comp << "}\n]}\n";
        return run_cli({"validate", "--variants", "1", dir.string()});
    };
    auto plain = index2d(", \"space\": \"2d\", \"steps\": 8");
    EXPECT_EQ(plain.code, 0) << plain.err;
    auto stale = index2d(", \"space\": \"3d\", \"steps\": 7");
    EXPECT_EQ(stale.code, 2);
    EXPECT_NE(stale.err.find("index.json:2: \"composition.json\" is a 2d worksheet: its entry needs \"space\": \"2d\""), std::string::npos) << stale.err;
    EXPECT_NE(stale.err.find("index.json:2: \"composition.json\" has 8 steps: its entry needs \"steps\": 8"), std::string::npos) << stale.err;
    // a 3D entry must say both (the CLI installs the 3D engine, so the 3D sheet loads)
    std::ofstream(dir / "turns.json") << turns_sheet;
    auto good = index(", \"space\": \"3d\", \"steps\": 1", ", \"steps\": 8");
    EXPECT_EQ(good.code, 0) << good.err;
    auto bare = index("", "");   // the 3D entry says neither
    EXPECT_EQ(bare.code, 2);
    EXPECT_NE(bare.err.find("index.json:3: \"turns.json\" is a 3d worksheet: its entry needs \"space\": \"3d\""), std::string::npos) << bare.err;
    EXPECT_NE(bare.err.find("index.json:3: \"turns.json\" has 1 steps: its entry needs \"steps\": 1"), std::string::npos) << bare.err;
    auto wrong = index(", \"space\": \"2d\", \"steps\": 2", ", \"steps\": 8");
    EXPECT_EQ(wrong.code, 2);
    EXPECT_NE(wrong.err.find("index.json:3: \"turns.json\" is a 3d worksheet"), std::string::npos) << wrong.err;
    EXPECT_NE(wrong.err.find("index.json:3: \"turns.json\" has 1 steps"), std::string::npos) << wrong.err;
    fs::remove_all(dir);
}

// A worksheet holding a 30,000-term chain (in an answer, a parameter's expression and a prompt's {{=…}}):
// exit 2 with file:line and the limit's message, never a crash.
TEST(ValidateCli, HugeExpressionChainsAreRefusedCleanly) {
    std::string c = "1";
    for (int i = 1; i < 30000; ++i) c += "+1";
    fs::path dir = fs::temp_directory_path() / ("tl_validate_chain_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const fs::path answer = dir / "chain-answer.json", prompt = dir / "chain-prompt.json";
    std::ofstream(answer) << "{\n  \"id\": \"chain-answer\",\n  \"title\": \"A long chain\",\n  \"section\": \"test\",\n"
                             "  \"steps\": [\n    {\n      \"kind\": \"matrix\",\n      \"title\": \"Long\",\n"
                             "      \"prompt\": \"Write it.\",\n      \"answer\": {\"expr\": \"T(" << c << ", 1)\"}\n    }\n  ]\n}\n";
    std::ofstream(prompt) << "{\n  \"id\": \"chain-prompt\",\n  \"title\": \"A long chain\",\n  \"section\": \"test\",\n"
                             "  \"steps\": [\n    {\n      \"kind\": \"matrix\",\n      \"title\": \"Long\",\n"
                             "      \"prompt\": \"Translate by {{=" << c << "}}.\",\n      \"answer\": {\"expr\": \"T(1, 1)\"}\n    }\n  ]\n}\n";
    for (const auto& f : {answer, prompt}) {
        auto r = run_cli({"validate", f.string()});
        EXPECT_EQ(r.code, 2) << f << "\n" << r.err.substr(0, 400);
        EXPECT_NE(r.err.find(f.string() + ":"), std::string::npos) << r.err.substr(0, 400);
        EXPECT_NE(r.err.find("too long"), std::string::npos) << r.err.substr(0, 400);
        EXPECT_NE(r.err.find("4096"), std::string::npos) << r.err.substr(0, 400);
    }
    auto all = run_cli({"validate", "--json", dir.string()});
    EXPECT_EQ(all.code, 2) << all.err.substr(0, 400);
    fs::remove_all(dir);
}
}  // namespace t_validate_cli_test
