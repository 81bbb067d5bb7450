// Runs the built tavs-profile binary ($TAVS_BINARY_DIR/tools/profile/tavs-profile) from tests.
#pragma once
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <sys/wait.h>

namespace tavs::test {

inline std::string profileBinary() {
    if (const char* dir = std::getenv("TAVS_BINARY_DIR")) return std::string(dir) + "/tools/profile/tavs-profile";
    // Without the variable: the test binary lives in <build>/tests.
    std::error_code ec;
    const auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
    return (self.parent_path().parent_path() / "tools" / "profile" / "tavs-profile").string();
}

// A fresh folder under the gtest temp dir, named after the running test.
inline std::filesystem::path freshDir(const std::string& tag = "") {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    auto dir = std::filesystem::path(::testing::TempDir()) / ("tavs_profile_" + std::string(info->name()) + tag);
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

inline std::string readFile(const std::filesystem::path& p) {
    std::ifstream f(p, std::ios::binary);
    std::stringstream ss;
    ss << f.rdbuf();
    return ss.str();
}

inline std::string quote(const std::string& s) {
    std::string out = "'";
    for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

struct ToolRun {
    int exitCode = -1;
    std::string out, err;
};

// Runs the tool with args (each quoted), capturing stdout and stderr into files under dir.
inline ToolRun runProfile(const std::vector<std::string>& args, const std::filesystem::path& dir) {
    std::string cmd = quote(profileBinary());
    // (Appended piecewise: GCC 12's -Wrestrict misfires on "literal" + std::string&&.)
    for (const auto& a : args) {
        cmd += ' ';
        cmd += quote(a);
    }
    const auto out = dir / "stdout.txt", err = dir / "stderr.txt";
    cmd += " >";
    cmd += quote(out.string());
    cmd += " 2>";
    cmd += quote(err.string());
    const int status = std::system(cmd.c_str());
    ToolRun r;
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = readFile(out);
    r.err = readFile(err);
    return r;
}

inline std::vector<std::vector<std::string>> readCsv(const std::filesystem::path& p) {
    std::vector<std::vector<std::string>> rows;
    std::stringstream ss(readFile(p));
    std::string line;
    while (std::getline(ss, line)) {
        std::vector<std::string> fields;
        std::stringstream ls(line);
        std::string f;
        while (std::getline(ls, f, ',')) fields.push_back(f);
        if (!line.empty() && line.back() == ',') fields.push_back("");
        rows.push_back(fields);
    }
    return rows;
}

}  // namespace tavs::test
