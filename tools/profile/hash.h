// FNV-1a 64: identifies scene files in the summary and keys the reference cache. Not cryptographic;
// it only has to tell different inputs apart.
#pragma once
#include <cstdint>
#include <string>
#include <string_view>

namespace tavs::profile {

class Fnv1a64 {
public:
    Fnv1a64& add(const void* data, size_t size);
    Fnv1a64& add(std::string_view s);
    uint64_t value() const { return h_; }
    std::string hex() const;

private:
    uint64_t h_ = 0xcbf29ce484222325ull;
};

struct FileDigest {
    uint64_t hash = 0;
    uint64_t bytes = 0;
    std::string hex;
};
FileDigest hashFile(const std::string& path);  // throws BadInput if unreadable

}  // namespace tavs::profile
