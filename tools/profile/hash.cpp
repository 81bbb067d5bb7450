#include "tools/profile/hash.h"

#include <cstdio>
#include <fstream>
#include <vector>

#include "core/error.h"

namespace tavs::profile {

Fnv1a64& Fnv1a64::add(const void* data, size_t size) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < size; ++i) {
        h_ ^= p[i];
        h_ *= 0x100000001b3ull;
    }
    return *this;
}

Fnv1a64& Fnv1a64::add(std::string_view s) {
    add(s.data(), s.size());
    return add("\0", 1);  // separator: ("ab","c") and ("a","bc") hash differently
}

std::string Fnv1a64::hex() const {
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h_));
    return buf;
}

FileDigest hashFile(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    if (!f) throwBadInput("cannot read " + path);
    Fnv1a64 h;
    FileDigest d;
    std::vector<char> buf(1 << 16);
    while (f) {
        f.read(buf.data(), std::streamsize(buf.size()));
        const auto n = size_t(f.gcount());
        h.add(buf.data(), n);
        d.bytes += n;
    }
    if (f.bad()) throwBadInput("cannot read " + path);
    d.hash = h.value();
    d.hex = h.hex();
    return d;
}

}  // namespace tavs::profile
