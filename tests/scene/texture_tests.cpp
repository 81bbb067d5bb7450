// Base-colour textures, samplers, images (file, data: URI, GLB bufferView), texture coordinates,
// KHR_texture_transform and alpha modes: what the loader reads, and one error per malformed input.
#include <cmath>

#include "gltf_builder.h"
#include "image_encode.h"
#include "scene/gltf_loader.h"

namespace tavs::scene::test {
namespace {

// 2 x 2 RGBA texels, row 0 at the top: red, green / blue, half-transparent white.
const std::vector<uint8_t> kTexels = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 128};

std::vector<unsigned char> png2x2() { return encodeImage("png", 2, 2, 4, kTexels); }

// The unit quad with TEXCOORD_0 = its xy and TEXCOORD_1 = (1 - x, y); material 0 has
// baseColorTexture 0 (source image 0, sampler 0); `image` is images[0].
GltfBuilder texturedQuad(const json& image, const json& sampler = json::object()) {
    GltfBuilder b = quadScene();
    const std::vector<glm::vec2> uv0 = {{0, 0}, {1, 0}, {1, 1}, {0, 1}}, uv1 = {{1, 0}, {0, 0}, {0, 1}, {1, 1}};
    const int t0 = b.addAccessor(b.addView(uv0.data(), uv0.size() * sizeof(glm::vec2)), 5126, 4, "VEC2");
    const int t1 = b.addAccessor(b.addView(uv1.data(), uv1.size() * sizeof(glm::vec2)), 5126, 4, "VEC2");
    json& prim = b.j["meshes"][0]["primitives"][0];
    prim["attributes"]["TEXCOORD_0"] = t0;
    prim["attributes"]["TEXCOORD_1"] = t1;
    prim["material"] = 0;
    b.j["materials"] = json::array({{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}});
    b.j["textures"] = json::array({{{"source", 0}, {"sampler", 0}}});
    b.j["samplers"] = json::array({sampler});
    b.j["images"] = json::array({image});
    return b;
}

// texturedQuad with images[0] = a PNG file next to the glTF.
GltfBuilder quadWithPngFile(const std::string& dir, const json& sampler = json::object()) {
    const auto png = png2x2();
    writeBytes(dir + "/tex.png", png.data(), png.size());
    return texturedQuad({{"uri", "tex.png"}}, sampler);
}

json& baseColorTexture(GltfBuilder& b) { return b.j["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]; }

void expectTexels(const Image& image) {
    EXPECT_EQ(image.width, 2u);
    EXPECT_EQ(image.height, 2u);
    EXPECT_EQ(image.rgba, kTexels);
}

TEST(SceneTextures, TexcoordsTextureSamplerAndImageFile) {
    const std::string dir = testDir();
    const Scene s = loadScene(quadWithPngFile(dir).write(dir, "tex.gltf"));
    const Mesh& m = s.meshes.at(0);
    ASSERT_EQ(m.texcoords[0].size(), 4u);
    ASSERT_EQ(m.texcoords[1].size(), 4u);
    EXPECT_EQ(m.texcoords[0][2], glm::vec2(1, 1));
    EXPECT_EQ(m.texcoords[1][0], glm::vec2(1, 0));
    ASSERT_TRUE(m.baseColorTexture);
    const TextureRef& t = *m.baseColorTexture;
    EXPECT_EQ(t.texCoord, 0u);
    EXPECT_EQ(t.uvTransform, glm::mat3(1.0f));
    EXPECT_EQ(t.sampler, Sampler{});  // undefined filters: trilinear; wrap: repeat
    EXPECT_EQ(m.alphaMode, AlphaMode::Opaque);
    EXPECT_EQ(m.alphaCutoff, 0.5f);
    ASSERT_EQ(s.images.size(), 1u);
    EXPECT_EQ(t.image, 0u);
    expectTexels(s.images[0]);
}

TEST(SceneTextures, SamplerFiltersAndWraps) {
    const std::string dir = testDir();
    const Scene s =
        loadScene(quadWithPngFile(dir, {{"magFilter", 9728}, {"minFilter", 9984}, {"wrapS", 33071}, {"wrapT", 33648}})
                      .write(dir, "tex.gltf"));
    const Sampler& sm = s.meshes.at(0).baseColorTexture->sampler;
    EXPECT_EQ(sm.mag, Filter::Nearest);
    EXPECT_EQ(sm.min, Filter::Nearest);
    EXPECT_EQ(sm.mip, MipFilter::Nearest);
    EXPECT_EQ(sm.wrapS, Wrap::ClampToEdge);
    EXPECT_EQ(sm.wrapT, Wrap::MirroredRepeat);
    for (auto [min, filter, mip] :
         {std::tuple{9728, Filter::Nearest, MipFilter::None}, std::tuple{9729, Filter::Linear, MipFilter::None},
          std::tuple{9985, Filter::Linear, MipFilter::Nearest}, std::tuple{9986, Filter::Nearest, MipFilter::Linear},
          std::tuple{9987, Filter::Linear, MipFilter::Linear}}) {
        const Scene t = loadScene(quadWithPngFile(dir, {{"minFilter", min}}).write(dir, "min.gltf"));
        EXPECT_EQ(t.meshes.at(0).baseColorTexture->sampler.min, filter) << min;
        EXPECT_EQ(t.meshes.at(0).baseColorTexture->sampler.mip, mip) << min;
    }
}

TEST(SceneTextures, DataUriImage) {
    GltfBuilder b = texturedQuad({{"uri", "data:image/png;base64," + base64(png2x2())}});
    const Scene s = loadScene(b.write(testDir(), "tex.gltf"));
    ASSERT_EQ(s.images.size(), 1u);
    expectTexels(s.images[0]);
}

TEST(SceneTextures, GlbBufferViewImage) {
    GltfBuilder b = texturedQuad(json::object());
    const auto png = png2x2();
    b.j["images"][0] = {{"bufferView", b.addView(png.data(), png.size())}, {"mimeType", "image/png"}};
    const Scene s = loadScene(b.write(testDir(), "tex.glb", Container::Glb));
    ASSERT_EQ(s.images.size(), 1u);
    expectTexels(s.images[0]);
}

TEST(SceneTextures, JpegAndGreyAlphaImages) {
    const std::string dir = testDir();
    const std::vector<uint8_t> grey = {10, 200, 90, 60};  // 2 x 1 grey + alpha
    const auto ga = encodeImage("png", 2, 1, 2, grey);
    GltfBuilder b = texturedQuad({{"uri", "data:image/png;base64," + base64(ga)}});
    Scene s = loadScene(b.write(dir, "ga.gltf"));
    EXPECT_EQ(s.images.at(0).rgba, (std::vector<uint8_t>{10, 10, 10, 200, 90, 90, 90, 60}));
    // A flat JPEG (8 x 8, one colour) decodes to that colour within the codec's rounding.
    const std::vector<uint8_t> flat(8 * 8 * 3, 0);
    std::vector<uint8_t> rgb = flat;
    for (size_t i = 0; i < rgb.size(); i += 3) rgb[i] = 200, rgb[i + 1] = 100, rgb[i + 2] = 50;
    const auto jpg = encodeImage("jpeg", 8, 8, 3, rgb);
    writeBytes(dir + "/tex.jpg", jpg.data(), jpg.size());
    s = loadScene(texturedQuad({{"uri", "tex.jpg"}}).write(dir, "jpg.gltf"));
    const Image& im = s.images.at(0);
    ASSERT_EQ(im.width, 8u);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(im.rgba[size_t(c)], rgb[size_t(c)], 3) << c;
    EXPECT_EQ(im.rgba[3], 255);
}

TEST(SceneTextures, TextureTransformMatrixAndTexCoordOverride) {
    const std::string dir = testDir();
    GltfBuilder b = quadWithPngFile(dir);
    const float r = 0.4f;
    baseColorTexture(b)["extensions"]["KHR_texture_transform"] = {
        {"offset", {0.25, -0.5}}, {"rotation", r}, {"scale", {2.0, 3.0}}, {"texCoord", 1}};
    b.j["extensionsUsed"] = {"KHR_texture_transform"};
    b.j["extensionsRequired"] = {"KHR_texture_transform"};
    const Scene s = loadScene(b.write(dir, "tt.gltf"));
    const TextureRef& t = *s.meshes.at(0).baseColorTexture;
    EXPECT_EQ(t.texCoord, 1u);
    // The extension's definition: uv' = T * R * S * (u, v, 1) with R = [cos sin; -sin cos].
    const glm::vec2 uv(0.3f, 0.7f);
    const glm::vec2 scaled(2.0f * uv.x, 3.0f * uv.y);
    const glm::vec2 rotated(std::cos(r) * scaled.x + std::sin(r) * scaled.y,
                            -std::sin(r) * scaled.x + std::cos(r) * scaled.y);
    const glm::vec3 got = t.uvTransform * glm::vec3(uv, 1.0f);
    EXPECT_NEAR(got.x, rotated.x + 0.25f, 1e-6f);
    EXPECT_NEAR(got.y, rotated.y - 0.5f, 1e-6f);
    EXPECT_NEAR(got.z, 1.0f, 1e-6f);
    EXPECT_TRUE(s.warnings.empty()) << "a rendered texture and its transform are not warned about: "
                                    << s.warnings.at(0).element;
}

// A reference that names no texture is ignored with a warning (warning_tests.cpp): the material renders
// with its factor.
TEST(SceneTextures, TextureIndexOutOfRangeRendersTheFactor) {
    const std::string dir = testDir();
    GltfBuilder b = quadWithPngFile(dir);
    baseColorTexture(b)["index"] = 3;
    const Scene s = loadScene(b.write(dir, "badindex.gltf"));
    EXPECT_FALSE(s.meshes.at(0).baseColorTexture.has_value());
    ASSERT_EQ(s.warnings.size(), 1u);
    EXPECT_EQ(s.warnings[0].element, "materials[0].pbrMetallicRoughness.baseColorTexture.index");
}

TEST(SceneTextures, AlphaModesAndCutoff) {
    const std::string dir = testDir();
    GltfBuilder b = quadWithPngFile(dir);
    b.j["materials"][0]["alphaMode"] = "MASK";
    b.j["materials"][0]["alphaCutoff"] = 0.3;
    Scene s = loadScene(b.write(dir, "mask.gltf"));
    EXPECT_EQ(s.meshes.at(0).alphaMode, AlphaMode::Mask);
    EXPECT_FLOAT_EQ(s.meshes.at(0).alphaCutoff, 0.3f);
    EXPECT_TRUE(s.warnings.empty()) << "MASK renders: no warning";
    b.j["materials"][0]["alphaMode"] = "BLEND";
    b.j["materials"][0].erase("alphaCutoff");
    s = loadScene(b.write(dir, "blend.gltf"));
    EXPECT_EQ(s.meshes.at(0).alphaMode, AlphaMode::Blend);
    EXPECT_FLOAT_EQ(s.meshes.at(0).alphaCutoff, 0.5f);
    ASSERT_EQ(s.warnings.size(), 1u) << "BLEND renders opaque: one warning";
    EXPECT_EQ(s.warnings[0].element, "materials[0].alphaMode");
}

TEST(SceneTextures, SharedImageLoadedOnceUnusedImageNotDecoded) {
    GltfBuilder b = texturedQuad({{"uri", "data:image/png;base64," + base64(png2x2())}});
    b.j["meshes"][0]["primitives"].push_back(b.j["meshes"][0]["primitives"][0]);
    b.j["materials"].push_back(b.j["materials"][0]);
    b.j["meshes"][0]["primitives"][1]["material"] = 1;
    // images[1] is not a PNG but no material uses it (only a normal map's texture does).
    b.j["images"].push_back({{"uri", "data:image/png;base64," + base64({1, 2, 3, 4})}});
    b.j["textures"].push_back({{"source", 1}});
    b.j["materials"][1]["normalTexture"] = {{"index", 1}};
    const Scene s = loadScene(b.write(testDir(), "shared.gltf"));
    ASSERT_EQ(s.meshes.size(), 2u);
    EXPECT_EQ(s.images.size(), 1u);
    EXPECT_EQ(s.meshes[0].baseColorTexture->image, 0u);
    EXPECT_EQ(s.meshes[1].baseColorTexture->image, 0u);
}

TEST(SceneTextures, NormalizedTexcoords) {
    GltfBuilder b = texturedQuad({{"uri", "data:image/png;base64," + base64(png2x2())}});
    const std::vector<uint16_t> uv = {0, 0, 65535, 0, 65535, 65535, 0, 32768};
    const int a = b.addAccessor(b.addView(uv.data(), uv.size() * 2), 5123, 4, "VEC2");
    b.j["accessors"][a]["normalized"] = true;
    b.j["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"] = a;
    const Scene s = loadScene(b.write(testDir(), "unorm.gltf"));
    EXPECT_EQ(s.meshes.at(0).texcoords[0][2], glm::vec2(1, 1));
    EXPECT_NEAR(s.meshes.at(0).texcoords[0][3].y, 32768.0f / 65535.0f, 1e-7f);
}

// --- Malformed input: one error each, naming the element.

struct Case {
    const char* name;
    std::function<void(GltfBuilder&, const std::string& dir)> edit;
    std::vector<std::string> needles;
    Container container = Container::DataUri;
};

class SceneTextureErrors : public ::testing::TestWithParam<Case> {};

TEST_P(SceneTextureErrors, RejectedWithOneLine) {
    const std::string dir = testDir();
    GltfBuilder b = quadWithPngFile(dir);
    GetParam().edit(b, dir);
    expectBadInput(b.write(dir, GetParam().container == Container::Glb ? "bad.glb" : "bad.gltf", GetParam().container),
                   GetParam().needles);
}

const Case kCases[] = {
    {"AlphaModeUnknown",
     [](GltfBuilder& b, auto&) { b.j["materials"][0]["alphaMode"] = "CUTOUT"; },
     {"materials[0].alphaMode", "CUTOUT"}},
    {"AlphaCutoffNegative",
     [](GltfBuilder& b, auto&) { b.j["materials"][0]["alphaCutoff"] = -0.1; },
     {"materials[0].alphaCutoff", "at least 0"}},
    {"AlphaCutoffNotNumber",
     [](GltfBuilder& b, auto&) { b.j["materials"][0]["alphaCutoff"] = "half"; },
     {"materials[0].alphaCutoff", "number"}},
    {"TexCoordBeyondOne",
     [](GltfBuilder& b, auto&) { baseColorTexture(b)["texCoord"] = 2; },
     {"baseColorTexture.texCoord", "TEXCOORD_2"}},
    {"TexCoordNegative",
     [](GltfBuilder& b, auto&) { baseColorTexture(b)["texCoord"] = -1; },
     {"baseColorTexture.texCoord", "negative"}},
    {"TexCoordSetMissing",
     [](GltfBuilder& b, auto&) {
         b.j["meshes"][0]["primitives"][0]["attributes"].erase("TEXCOORD_1");
         baseColorTexture(b)["texCoord"] = 1;
     },
     {"meshes[0].primitives[0]", "TEXCOORD_1", "does not have"}},
    {"TexcoordNotVec2",
     [](GltfBuilder& b, auto&) {
         b.j["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"] =
             b.addVec3({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}});
     },
     {"TEXCOORD_0", "VEC2"}},
    {"TexcoordCountMismatch",
     [](GltfBuilder& b, auto&) {
         const std::vector<glm::vec2> uv = {{0, 0}, {1, 0}, {1, 1}};
         b.j["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"] =
             b.addAccessor(b.addView(uv.data(), uv.size() * 8), 5126, 3, "VEC2");
     },
     {"TEXCOORD_0", "count 3"}},
    {"TextureWithoutSource",
     [](GltfBuilder& b, auto&) { b.j["textures"][0].erase("source"); },
     {"textures[0]", "no source"}},
    {"SamplerMagFilterInvalid",
     [](GltfBuilder& b, auto&) { b.j["samplers"][0]["magFilter"] = 9984; },
     {"samplers[0].magFilter", "9984"}},
    {"SamplerWrapInvalid", [](GltfBuilder& b, auto&) { b.j["samplers"][0]["wrapT"] = 7; }, {"samplers[0].wrapT", "7"}},
    {"ImageUriAndBufferView",
     [](GltfBuilder& b, auto&) { b.j["images"][0]["bufferView"] = 0; },
     {"images[0]", "exactly one of uri and bufferView"}},
    {"ImageWithoutSource",
     [](GltfBuilder& b, auto&) { b.j["images"][0] = json::object(); },
     {"images[0]", "exactly one of uri and bufferView"}},
    {"ImageBufferViewWithoutMimeType",
     [](GltfBuilder& b, auto&) {
         const auto png = png2x2();
         b.j["images"][0] = {{"bufferView", b.addView(png.data(), png.size())}};
     },
     {"images[0].mimeType", "required"},
     Container::Glb},
    {"ImageMimeTypeUnsupported",
     [](GltfBuilder& b, auto&) { b.j["images"][0]["mimeType"] = "image/webp"; },
     {"images[0].mimeType", "image/webp"}},
    {"ImageMimeTypeDisagrees",
     [](GltfBuilder& b, auto&) { b.j["images"][0]["mimeType"] = "image/jpeg"; },
     {"images[0]", "mimeType is image/jpeg", "image/png"}},
    {"ImageFileMissing",
     [](GltfBuilder& b, auto&) { b.j["images"][0]["uri"] = "nowhere.png"; },
     {"images[0]", "cannot read 'nowhere.png'"}},
    {"ImageNotAnImage",
     [](GltfBuilder& b, const std::string& dir) {
         const std::string text = "not an image";
         writeBytes(dir + "/text.png", text.data(), text.size());
         b.j["images"][0]["uri"] = "text.png";
     },
     {"images[0]", "not a PNG or JPEG"}},
    {"ImageTruncatedPng",
     [](GltfBuilder& b, const std::string& dir) {
         auto png = png2x2();
         png.resize(png.size() / 2);
         writeBytes(dir + "/cut.png", png.data(), png.size());
         b.j["images"][0]["uri"] = "cut.png";
     },
     {"images[0]", "undecodable image/png"}},
    {"ImageDataUriNotImage",
     [](GltfBuilder& b, auto&) {
         b.j["images"][0]["uri"] = "data:image/png;base64," + base64({1, 2, 3, 4, 5, 6});
     },
     {"images[0]", "not a PNG or JPEG"}},
    {"ImageTooLarge",
     [](GltfBuilder& b, auto&) {
         const auto wide = encodeImage("png", 8193, 1, 1, std::vector<uint8_t>(8193, 0));
         b.j["images"][0]["uri"] = "data:image/png;base64," + base64(wide);
     },
     {"images[0]", "8193 x 1 exceeds"}},
    {"TransformOffsetShape",
     [](GltfBuilder& b, auto&) {
         baseColorTexture(b)["extensions"]["KHR_texture_transform"] = {{"offset", {1}}};
     },
     {"KHR_texture_transform.offset", "2 numbers"}},
    {"TransformRotationNotNumber",
     [](GltfBuilder& b, auto&) {
         baseColorTexture(b)["extensions"]["KHR_texture_transform"] = {{"rotation", "quarter"}};
     },
     {"KHR_texture_transform.rotation", "number"}},
    {"TransformTexCoordBeyondOne",
     [](GltfBuilder& b, auto&) {
         baseColorTexture(b)["extensions"]["KHR_texture_transform"] = {{"texCoord", 5}};
     },
     {"KHR_texture_transform.texCoord", "TEXCOORD_5"}},
};

INSTANTIATE_TEST_SUITE_P(Cases, SceneTextureErrors, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<Case>& p) { return std::string(p.param.name); });

}  // namespace
}  // namespace tavs::scene::test
