// tavs-profile as a program: its files parse and hold the expected fields, bad arguments exit 2, and
// Ctrl-C still leaves complete partial output.
#include <algorithm>
#include <chrono>
#include <map>
#include <csignal>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include "io/image_io.h"
#include "profile/tool_runner.h"
#include "tools/profile/frame_plot.h"

namespace tavs::test {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

const std::vector<std::string> kSmall = {"--size", "64x64", "--shadow-map", "256", "--steps", "16"};

std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
}

TEST(ProfileCli, WritesCsvJsonAndTrace) {
    const auto dir = freshDir();
    const auto r = runProfile(with(kSmall, {"--frames", "4", "--warmup", "1", "--csv", (dir / "f.csv").string(),
                                            "--json", (dir / "s.json").string(), "--trace", (dir / "t.json").string()}),
                              dir);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("frame (GPU)"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("attribution:"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("\nstage "), std::string::npos) << "the table ends with a stage summary\n" << r.out;

    const json s = json::parse(readFile(dir / "s.json"));
    for (const char* k :
         {"device", "settings", "scene", "passes", "stages", "gpu_frame", "cpu_frame", "attribution", "frames"})
        EXPECT_TRUE(s.contains(k)) << k;
    EXPECT_FALSE(s["device"]["name"].get<std::string>().empty());
    EXPECT_TRUE(s["device"].contains("driver_info"));
    EXPECT_EQ(s["scene"]["fnv1a64"].get<std::string>().size(), 16u);
    EXPECT_EQ(s["settings"]["width"], 64);
    EXPECT_EQ(s["settings"]["method"], "hybrid");
    EXPECT_EQ(s["frames_measured"], 4);
    EXPECT_FALSE(s["interrupted"].get<bool>());
    ASSERT_FALSE(s["passes"].empty());
    for (const auto& p : s["passes"]) {
        for (const char* k :
             {"name", "frames", "mean_ms", "median_ms", "p95_ms", "min_ms", "max_ms", "share", "skipped_frames"})
            EXPECT_TRUE(p.contains(k)) << k;
        EXPECT_GT(p["mean_ms"].get<double>(), 0.0);
        EXPECT_TRUE(p.contains("stage")) << p["name"];
    }
    std::map<std::string, std::string> stageOf;
    for (const auto& p : s["passes"]) stageOf[p["name"]] = p["stage"];
    EXPECT_EQ(stageOf["scatter_hybrid"], "march");
    EXPECT_EQ(stageOf["shadow_volumes"], "volumes");
    ASSERT_FALSE(s["stages"].empty());
    double shares = 0.0;
    for (const auto& st : s["stages"]) {
        for (const char* k : {"name", "frames", "mean_ms", "median_ms", "p95_ms", "share"})
            EXPECT_TRUE(st.contains(k)) << k;
        shares += st["share"].get<double>();
    }
    EXPECT_NEAR(shares,
                s["attribution"]["pass_sum_ms"]["mean_ms"].get<double>() / s["gpu_frame"]["mean_ms"].get<double>(),
                1e-6)
        << "the stages' shares add up to the mean pass sum over the mean GPU frame";
    EXPECT_FALSE(s.contains("temporal")) << "decisions only for the temporal method";
    const auto& a = s["attribution"];
    EXPECT_LE(a["pass_sum_ms"]["mean_ms"].get<double>(), s["gpu_frame"]["mean_ms"].get<double>() * (1 + 1e-9) + 1e-6);
    EXPECT_GE(a["gpu_gap_ms"]["min_ms"].get<double>(), -1e-6);

    // CSV: one row per frame and pass, matching each frame's plan in the summary.
    const auto rows = readCsv(dir / "f.csv");
    ASSERT_GE(rows.size(), 2u);
    EXPECT_EQ(rows[0], (std::vector<std::string>{"frame", "stage", "pass", "begin_ms", "end_ms", "ms"}));
    std::map<int, std::vector<std::string>> byFrame;
    std::map<int, std::map<std::string, double>> stageMs;  // frame -> stage -> sum of its passes
    for (size_t i = 1; i < rows.size(); ++i) {
        ASSERT_EQ(rows[i].size(), 6u);
        EXPECT_EQ(rows[i][1], stageOf[rows[i][2]]) << rows[i][2];
        EXPECT_LE(std::stod(rows[i][3]), std::stod(rows[i][4]));
        EXPECT_GT(std::stod(rows[i][5]), 0.0);
        byFrame[std::stoi(rows[i][0])].push_back(rows[i][2]);
        stageMs[std::stoi(rows[i][0])][rows[i][1]] += std::stod(rows[i][5]);
    }
    ASSERT_EQ(s["frames"].size(), 4u);
    for (const auto& f : s["frames"]) {
        const int k = f["frame"].get<int>();
        EXPECT_EQ(byFrame[k], f["plan"].get<std::vector<std::string>>());
        // The JSON's per-frame stage times are the sums of the CSV's passes of each stage.
        ASSERT_EQ(f["stages"].size(), stageMs[k].size()) << "frame " << k;
        for (const auto& [stage, ms] : stageMs[k]) EXPECT_NEAR(f["stages"][stage].get<double>(), ms, 1e-5) << stage;
    }

    // Trace: named GPU and CPU tracks, complete events with durations.
    const json t = json::parse(readFile(dir / "t.json"));
    ASSERT_TRUE(t["traceEvents"].is_array());
    // GPU passes carry their stage as the category and lie inside a "stage" event on the same track.
    size_t gpuPasses = 0, cpu = 0, names = 0;
    std::vector<json> stageSpans;
    for (const auto& e : t["traceEvents"])
        if (e["ph"] == "X" && e["cat"] == "stage") stageSpans.push_back(e);
    for (const auto& e : t["traceEvents"]) {
        if (e["ph"] == "M") ++names;
        if (e["ph"] != "X") continue;
        EXPECT_GE(e["dur"].get<double>(), 0.0);
        EXPECT_TRUE(e.contains("ts") && e.contains("pid") && e.contains("tid"));
        if (e["cat"] == "cpu") ++cpu;
        if (e["cat"] == "cpu" || e["cat"] == "gpu" || e["cat"] == "stage") continue;
        ++gpuPasses;
        EXPECT_EQ(e["cat"], stageOf[e["name"]]) << e["name"];
        const double b = e["ts"].get<double>(), end = b + e["dur"].get<double>();
        const bool nested = std::any_of(stageSpans.begin(), stageSpans.end(), [&](const json& st) {
            return st["tid"] == e["tid"] && st["name"] == e["cat"] && st["ts"].get<double>() <= b + 1e-3 &&
                   st["ts"].get<double>() + st["dur"].get<double>() >= end - 1e-3;
        });
        EXPECT_TRUE(nested) << e["name"] << " is not inside a '" << e["cat"] << "' stage event";
    }
    EXPECT_EQ(gpuPasses, rows.size() - 1);
    EXPECT_GE(stageSpans.size(), 4u * 4u) << "shadow, surface, volumes, march, combine per frame";
    EXPECT_EQ(cpu, 3u * 4u);  // record, submit, wait per frame
    EXPECT_GE(names, 4u);
}

TEST(ProfileCli, TemporalRunCountsDecisionsAndMaskCoverage) {
    const auto dir = freshDir();
    const auto r = runProfile(with(kSmall, {"--method", "temporal", "--frames", "5", "--warmup", "1", "--json",
                                            (dir / "s.json").string(), "--plot", (dir / "run.png").string()}),
                              dir);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("temporal: 5 frame(s): full "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("mask coverage"), std::string::npos) << r.out;
    const json s = json::parse(readFile(dir / "s.json"));
    ASSERT_TRUE(s.contains("temporal"));
    size_t counted = 0, masked = 0;
    for (const auto& [mode, n] : s["temporal"]["modes"].items()) counted += n.get<size_t>();
    EXPECT_EQ(counted, 5u);
    for (const auto& f : s["frames"]) {
        const std::string mode = f["temporal"]["mode"];
        EXPECT_FALSE(f["temporal"]["reason"].get<std::string>().empty());
        if (mode != "masked") continue;
        ++masked;
        ASSERT_TRUE(f["temporal"]["mask_coverage"].is_number()) << "frame " << f["frame"];
        EXPECT_GT(f["temporal"]["mask_coverage"].get<double>(), 0.0);
        EXPECT_LT(f["temporal"]["mask_coverage"].get<double>(), 1.0);
    }
    EXPECT_GE(masked, 3u) << "the default scene's animation gives masked frames";
    EXPECT_EQ(s["temporal"]["mask_coverage"]["frames"].get<size_t>(), masked);
    // The plot of the run (its bars are counted in frame_plot_test.cpp): a PNG of the plot's size.
    const io::ImageRgba png = io::readImage((dir / "run.png").string());
    EXPECT_EQ(png.width, uint32_t(profile::kFramePlotWidth));
    EXPECT_EQ(png.height, uint32_t(profile::kFramePlotHeight));
}

// --differential: on, masked frames run scatter_delta (the default scene's torus moves); off, none does.
TEST(ProfileCli, DifferentialOnAndOff) {
    const auto dir = freshDir();
    for (const std::string value : {"on", "off"}) {
        const auto r = runProfile(with(kSmall, {"--method", "temporal", "--frames", "4", "--warmup", "1", "--json",
                                                (dir / "d.json").string(), "--differential", value}),
                                  dir);
        ASSERT_EQ(r.exitCode, 0) << r.err;
        const json s = json::parse(readFile(dir / "d.json"));
        size_t corrected = 0;
        for (const auto& f : s["frames"])
            for (const auto& p : f["plan"]) corrected += p.get<std::string>() == "scatter_delta";
        if (value == "on")
            EXPECT_GT(corrected, 0u);
        else
            EXPECT_EQ(corrected, 0u);
    }
}

TEST(ProfileCli, BadArgumentsExit2WithOneLine) {
    const auto dir = freshDir();
    const std::vector<std::vector<std::string>> cases = {
        {"--frames", "0"},
        {"--method", "bogus"},
        {"--size", "0x4"},
        {"--no-such-flag"},
        {"--refresh", "3", "--method", "hybrid"},
        {"--differential", "off", "--method", "hybrid"},
        {"--differential", "maybe", "--method", "temporal"},
        {"/no/such/scene.glb"},
        {"sweep", "--steps-list", "8,x"},
        {"sweep", "--methods", "full,nope"},
        {"sweep", "--tolerance", "0"},
        {"sweep", "--png", "plot.jpg"},
        {"sweep", "--svg", "plot.png"},
        {"--plot", "run.gif"},
    };
    for (const auto& args : cases) {
        const auto r = runProfile(args, dir);
        EXPECT_EQ(r.exitCode, 2) << args[0] << ": " << r.err;
        EXPECT_NE(r.err.find("tavs-profile: error: "), std::string::npos) << r.err;
    }
}

TEST(ProfileCli, InterruptStillWritesParseablePartialOutput) {
    const auto dir = freshDir();
    const auto csv = dir / "f.csv", js = dir / "s.json", trace = dir / "t.json", err = dir / "stderr.txt";
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
        // Child: many frames, progress lines on stderr tell the parent it is rendering.
        if (!freopen(err.c_str(), "w", stderr) || !freopen((dir / "stdout.txt").c_str(), "w", stdout)) _exit(99);
        const std::string bin = profileBinary();
        std::vector<std::string> args =
            with({bin}, with(kSmall, {"--frames", "100000", "--warmup", "0", "--progress", "--csv", csv.string(),
                                      "--json", js.string(), "--trace", trace.string()}));
        std::vector<char*> argv;
        for (auto& a : args) argv.push_back(a.data());
        argv.push_back(nullptr);
        execv(bin.c_str(), argv.data());
        _exit(98);
    }
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (readFile(err).find(" frames, ") == std::string::npos && std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    kill(pid, SIGINT);
    int status = 0;
    ASSERT_EQ(waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFEXITED(status)) << readFile(err);
    EXPECT_EQ(WEXITSTATUS(status), 130) << readFile(err);

    const json s = json::parse(readFile(js));
    EXPECT_TRUE(s["interrupted"].get<bool>());
    EXPECT_GT(s["frames_measured"].get<int>(), 0);
    EXPECT_LT(s["frames_measured"].get<int>(), 100000);
    EXPECT_EQ(s["frames"].size(), s["frames_measured"].get<size_t>());
    const json t = json::parse(readFile(trace));
    EXPECT_TRUE(t["traceEvents"].is_array());
    EXPECT_GT(readCsv(csv).size(), 1u);
    for (const auto& e : fs::directory_iterator(dir))
        EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
}

}  // namespace
}  // namespace tavs::test
