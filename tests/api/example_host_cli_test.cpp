// tavs-example-host as a user runs it: the host's own shadow map (standard and reversed-Z) and tavs's,
// each with the validation layer on (the tool exits 1 on any validation error), writing a PFM of the
// expected size; bad arguments and a missing scene exit 2.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

namespace {

int run(const std::string& args) {
    const std::string cmd = "'" TAVS_EXAMPLE_HOST_EXE "' " + args + " > /dev/null 2>&1";
    const int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(ExampleHostCli, EveryShadowSourceRendersCleanly) {
    for (const char* shadow : {"host", "host-reversed-z", "tavs"}) {
        const std::filesystem::path out = std::filesystem::temp_directory_path() /
                                          ("tavs_example_host_" + std::to_string(::getpid()) + "_" + shadow + ".pfm");
        std::filesystem::remove(out);
        ASSERT_EQ(run(std::string("--validation --size 48x32 --frames 2 --method temporal --shadow ") + shadow +
                      " --out '" + out.string() + "'"),
                  0)
            << shadow;
        // "PF\n48 32\n-1.0\n" + 48 * 32 RGB floats.
        EXPECT_EQ(std::filesystem::file_size(out), std::string("PF\n48 32\n-1.0\n").size() + 48u * 32u * 3u * 4u)
            << shadow;
        std::filesystem::remove(out);
    }
}

TEST(ExampleHostCli, BadArgumentsAreUsageErrors) {
    EXPECT_EQ(run("--shadow sometimes"), 2);
    EXPECT_EQ(run("--size 0x0"), 2);
    EXPECT_EQ(run("--scene /nonexistent/scene.glb"), 2);
}

}  // namespace
