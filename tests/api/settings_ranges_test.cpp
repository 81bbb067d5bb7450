// Every Settings field outside the range tavs/tavs.h documents is InvalidArgument, with a log message
// naming the field, from createPass (checked before the device is touched) and from setSettings.
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "host_support.h"

namespace tavs::test {
namespace {

struct Log {
    std::vector<std::string> errors;
    static void callback(void* user, tavs::LogLevel level, const char* message) {
        if (level == tavs::LogLevel::Error) static_cast<Log*>(user)->errors.emplace_back(message);
    }
    bool names(const std::string& field) const {
        for (const auto& e : errors)
            if (e.find("Settings." + field) != std::string::npos) return true;
        return false;
    }
};

tavs::Settings valid() {
    tavs::Settings s;
    s.width = 32;
    s.height = 24;
    return s;
}

struct OutOfRange {
    const char* field;
    std::function<void(tavs::Settings&)> set;
};

const float kNaN = std::numeric_limits<float>::quiet_NaN();
const float kInf = std::numeric_limits<float>::infinity();

const std::vector<OutOfRange>& outOfRange() {
    static const std::vector<OutOfRange> cases = {
        {"width", [](tavs::Settings& s) { s.width = 0; }},
        {"width", [](tavs::Settings& s) { s.width = 16385; }},
        {"height", [](tavs::Settings& s) { s.height = 0; }},
        {"height", [](tavs::Settings& s) { s.height = 16385; }},
        {"method", [](tavs::Settings& s) { s.method = static_cast<tavs::Method>(3); }},
        {"steps", [](tavs::Settings& s) { s.steps = 0; }},
        {"steps", [](tavs::Settings& s) { s.steps = 4097; }},
        {"maskThreshold", [](tavs::Settings& s) { s.maskThreshold = -0.01f; }},
        {"maskThreshold", [](tavs::Settings& s) { s.maskThreshold = 1.01f; }},
        {"maskThreshold", [](tavs::Settings& s) { s.maskThreshold = kNaN; }},
        {"maskDilationTexels", [](tavs::Settings& s) { s.maskDilationTexels = 1.49f; }},
        {"maskDilationTexels", [](tavs::Settings& s) { s.maskDilationTexels = 64.5f; }},
        {"shadowMapSize", [](tavs::Settings& s) { s.shadowMapSize = 15; }},
        {"shadowMapSize", [](tavs::Settings& s) { s.shadowMapSize = 16385; }},
        {"shadowBiasConstant", [](tavs::Settings& s) { s.shadowBiasConstant = -0.5f; }},
        {"shadowBiasConstant", [](tavs::Settings& s) { s.shadowBiasConstant = kInf; }},
        {"shadowBiasSlope", [](tavs::Settings& s) { s.shadowBiasSlope = -1.0f; }},
        {"shadowBiasSlope", [](tavs::Settings& s) { s.shadowBiasSlope = kNaN; }},
        {"marchScale", [](tavs::Settings& s) { s.marchScale = 0; }},
        {"marchScale", [](tavs::Settings& s) { s.marchScale = 3; }},
        {"marchScale", [](tavs::Settings& s) { s.marchScale = 8; }},
    };
    return cases;
}

class SettingsRanges : public HostTest {};

TEST_F(SettingsRanges, CreatePassNamesTheField) {
    for (size_t i = 0; i < outOfRange().size(); ++i) {
        const OutOfRange& c = outOfRange()[i];
        Log log;
        tavs::HostDevice hd = hostDevice().hostDevice(2);
        hd.log = &Log::callback;
        hd.logUser = &log;
        tavs::Settings s = valid();
        c.set(s);
        std::unique_ptr<tavs::VolumetricPass> pass;
        EXPECT_EQ(tavs::createPass(hd, s, &pass), tavs::Status::InvalidArgument)
            << "case " << i << " (" << c.field << ")";
        EXPECT_FALSE(pass);
        EXPECT_TRUE(log.names(c.field)) << "case " << i << ": no message names Settings." << c.field;
        EXPECT_EQ(log.errors.size(), 1u) << "case " << i << ": one line per failure";
    }
}

TEST_F(SettingsRanges, SetSettingsNamesTheFieldAndKeepsThePass) {
    Log log;
    tavs::HostDevice hd = hostDevice().hostDevice(2);
    hd.log = &Log::callback;
    hd.logUser = &log;
    std::unique_ptr<tavs::VolumetricPass> pass;
    ASSERT_EQ(tavs::createPass(hd, valid(), &pass), tavs::Status::Ok);
    for (size_t i = 0; i < outOfRange().size(); ++i) {
        const OutOfRange& c = outOfRange()[i];
        log.errors.clear();
        tavs::Settings s = valid();
        c.set(s);
        EXPECT_EQ(pass->setSettings(s), tavs::Status::InvalidArgument) << "case " << i << " (" << c.field << ")";
        EXPECT_TRUE(log.names(c.field)) << "case " << i << ": no message names Settings." << c.field;
    }
    // The range ends are valid (the largest sizes are left out: they would allocate gigabytes).
    tavs::Settings edges = valid();
    edges.width = 1;
    edges.height = 1;
    edges.steps = 4096;
    edges.maskThreshold = 1.0f;
    edges.maskDilationTexels = 1.5f;
    edges.shadowMapSize = 16;
    edges.shadowBiasConstant = 0.0f;
    edges.shadowBiasSlope = 0.0f;
    EXPECT_EQ(pass->setSettings(edges), tavs::Status::Ok);
    edges.maskThreshold = 0.0f;
    edges.maskDilationTexels = 64.0f;
    edges.steps = 1;
    EXPECT_EQ(pass->setSettings(edges), tavs::Status::Ok);
    for (tavs::Method method : {tavs::Method::Hybrid, tavs::Method::Temporal})
        for (uint32_t scale : {2u, 4u}) {
            edges.method = method;
            edges.marchScale = scale;
            EXPECT_EQ(pass->setSettings(edges), tavs::Status::Ok) << "marchScale " << scale;
        }
}

}  // namespace
}  // namespace tavs::test
