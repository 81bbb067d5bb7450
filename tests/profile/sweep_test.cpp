// tavs-profile sweep: the error of the full method falls with steps, the front is marked, the plots
// are written, and the reference is rendered once and then reused from the cache.
#include <map>

#include <gtest/gtest.h>

#include "io/image_io.h"
#include "profile/tool_runner.h"
#include "tools/profile/plot.h"

namespace tavs::test {
namespace {

namespace fs = std::filesystem;

TEST(ProfileSweep, ErrorFallsWithStepsAndReferenceIsCached) {
    const auto dir = freshDir();
    const std::vector<std::string> args = {"sweep",
                                           "--size",
                                           "64x64",
                                           "--shadow-map",
                                           "256",
                                           "--methods",
                                           "full,hybrid",
                                           "--marches",
                                           "plain,minmax",
                                           "--steps-list",
                                           "4,16,64",
                                           "--frames",
                                           "2",
                                           "--warmup",
                                           "1",
                                           "--reference-steps",
                                           "512",
                                           "--cache",
                                           (dir / "cache").string(),
                                           "--csv",
                                           (dir / "s.csv").string(),
                                           "--svg",
                                           (dir / "s.svg").string(),
                                           "--png",
                                           (dir / "s.png").string()};
    const auto first = runProfile(args, dir);
    ASSERT_EQ(first.exitCode, 0) << first.err;
    EXPECT_NE(first.err.find("rendering"), std::string::npos) << first.err;
    EXPECT_EQ(first.err.find("cached"), std::string::npos) << first.err;

    const auto rows = readCsv(dir / "s.csv");
    ASSERT_EQ(rows.size(), 1u + 12u);
    const auto& h = rows[0];
    auto col = [&](const std::string& name) { return size_t(std::find(h.begin(), h.end(), name) - h.begin()); };
    for (const char* c : {"method", "march", "steps", "median_gpu_ms", "rmse_rel", "max_abs_rel", "psnr_db",
                          "frac_above_tol", "pareto"})
        ASSERT_LT(col(c), h.size()) << c;
    std::vector<double> fullErr;
    std::map<std::string, std::vector<double>> errByMarch;  // method/steps -> the error of each march
    size_t front = 0;
    for (size_t i = 1; i < rows.size(); ++i) {
        ASSERT_EQ(rows[i].size(), h.size());
        EXPECT_GT(std::stod(rows[i][col("median_gpu_ms")]), 0.0);
        const double err = std::stod(rows[i][col("rmse_rel")]);
        if (rows[i][col("method")] == "full" && rows[i][col("march")] == "plain") fullErr.push_back(err);
        errByMarch[rows[i][col("method")] + "/" + rows[i][col("steps")]].push_back(err);
        front += rows[i][col("pareto")] == "1";
    }
    // The march only changes how cells are visited: the same error, up to float rounding.
    for (const auto& [config, errs] : errByMarch) {
        ASSERT_EQ(errs.size(), 2u) << config;
        EXPECT_NEAR(errs[0], errs[1], 2e-4 + 1e-2 * errs[0]) << config;
    }
    ASSERT_EQ(fullErr.size(), 3u);
    EXPECT_GT(fullErr[0], fullErr[1]) << "full: 4 steps must be worse than 16";
    EXPECT_GT(fullErr[1], fullErr[2]) << "full: 16 steps must be worse than 64";
    EXPECT_GE(front, 1u);
    const std::string svg = readFile(dir / "s.svg");
    EXPECT_NE(svg.find("<svg"), std::string::npos);
    EXPECT_NE(svg.find("</svg>"), std::string::npos);
    const io::ImageRgba png = io::readImage((dir / "s.png").string());
    EXPECT_EQ(png.width, uint32_t(profile::kPlotWidth));
    EXPECT_EQ(png.height, uint32_t(profile::kPlotHeight));

    std::vector<fs::path> manifests;
    for (const auto& e : fs::directory_iterator(dir / "cache"))
        if (e.path().extension() == ".json") manifests.push_back(e.path());
    ASSERT_EQ(manifests.size(), 1u);
    const auto mtime = fs::last_write_time(manifests[0]);

    const auto second = runProfile(args, dir);
    ASSERT_EQ(second.exitCode, 0) << second.err;
    EXPECT_NE(second.err.find("cached"), std::string::npos) << second.err;
    EXPECT_EQ(second.err.find("rendering"), std::string::npos) << "the reference was rendered again: " << second.err;
    EXPECT_EQ(fs::last_write_time(manifests[0]), mtime);
    EXPECT_EQ(readCsv(dir / "s.csv").size(), rows.size());
}

// --scales adds reduced-resolution rows for every method, each within a little of its scale-1 row's error
// against the reference (the temporal method's equal to hybrid's at the same scale); a scale other than 1,
// 2, 4 is bad input.
TEST(ProfileSweep, ScalesAddRowsForEveryMethod) {
    const auto dir = freshDir();
    std::vector<std::string> args = {"sweep",
                                     "--size",
                                     "48x48",
                                     "--shadow-map",
                                     "256",
                                     "--methods",
                                     "hybrid,temporal",
                                     "--marches",
                                     "plain",
                                     "--scales",
                                     "1,2,4",
                                     "--steps-list",
                                     "16",
                                     "--frames",
                                     "1",
                                     "--warmup",
                                     "1",
                                     "--reference-steps",
                                     "128",
                                     "--cache",
                                     (dir / "cache").string(),
                                     "--csv",
                                     (dir / "s.csv").string(),
                                     "--svg",
                                     "",
                                     "--png",
                                     ""};
    const auto run = runProfile(args, dir);
    ASSERT_EQ(run.exitCode, 0) << run.err;
    const auto rows = readCsv(dir / "s.csv");
    ASSERT_EQ(rows.size(), 1u + 6u);
    const auto& h = rows[0];
    auto col = [&](const std::string& name) { return size_t(std::find(h.begin(), h.end(), name) - h.begin()); };
    ASSERT_LT(col("scale"), h.size());
    std::map<std::string, double> err;  // method/scale -> rmse_rel
    for (size_t i = 1; i < rows.size(); ++i)
        err[rows[i][col("method")] + "/" + rows[i][col("scale")]] = std::stod(rows[i][col("rmse_rel")]);
    for (const char* s : {"hybrid/1", "hybrid/2", "hybrid/4", "temporal/1", "temporal/2", "temporal/4"})
        ASSERT_EQ(err.count(s), 1u) << s;
    for (const char* s : {"hybrid/2", "hybrid/4"}) EXPECT_LE(err[s], err["hybrid/1"] + 2e-2) << s;
    for (const char* s : {"2", "4"})
        EXPECT_NEAR(err[std::string("temporal/") + s], err[std::string("hybrid/") + s], 1e-4) << "scale " << s;

    args[10] = "1,3";
    const auto bad = runProfile(args, dir);
    EXPECT_EQ(bad.exitCode, 2) << bad.err;
    EXPECT_NE(bad.err.find("--scales"), std::string::npos) << bad.err;
}

}  // namespace
}  // namespace tavs::test
