// Links the installed tavs and calls it without a GPU: status names, null handles and a version
// mismatch must come back as status codes.
#include <cstdio>
#include <memory>
#include <string_view>

#include <tavs/tavs.h>

int main() {
    int failures = 0;
    auto expect = [&](bool ok, const char* what) {
        if (!ok) {
            std::fprintf(stderr, "tavs consumer: FAILED: %s\n", what);
            ++failures;
        }
    };
    expect(std::string_view(tavs::statusName(tavs::Status::Ok)) == "Ok", "statusName(Ok)");
    tavs::Settings settings;
    settings.width = 64;
    settings.height = 64;
    std::unique_ptr<tavs::VolumetricPass> pass;
    expect(tavs::createPass(tavs::HostDevice{}, settings, &pass) == tavs::Status::InvalidArgument,
           "null handles -> InvalidArgument");
    expect(!pass, "no pass after a failure");
    tavs::HostDevice newer;
    newer.headerVersion = TAVS_MAKE_VERSION(TAVS_VERSION_MAJOR + 1, 0, 0);
    expect(tavs::createPass(newer, settings, &pass) == tavs::Status::VersionMismatch,
           "major mismatch -> VersionMismatch");
    if (failures) return 1;
    std::printf("tavs consumer: ok (tavs %d.%d.%d)\n", TAVS_VERSION_MAJOR, TAVS_VERSION_MINOR, TAVS_VERSION_PATCH);
    return 0;
}
