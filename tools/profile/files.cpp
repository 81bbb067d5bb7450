#include "tools/profile/files.h"

#include <filesystem>

#include "core/error.h"

namespace tavs::profile {

void prepareOutputPath(const std::string& path, const char* option) {
    namespace fs = std::filesystem;
    if (path.empty()) throwBadInput(std::string(option) + ": empty path");
    const fs::path p(path);
    std::error_code ec;
    if (fs::is_directory(p, ec)) throwBadInput(std::string(option) + ": " + path + " is a folder");
    if (p.has_parent_path()) {
        fs::create_directories(p.parent_path(), ec);
        if (ec)
            throwBadInput(std::string(option) + ": cannot create " + p.parent_path().string() + ": " + ec.message());
    }
}

}  // namespace tavs::profile
