// Hostile input against the glTF 2.0 rules a file can break while every byte range is fine: the
// asset version, required extensions, accessor alignment, enums and ranges of properties tavs does
// not render, absurd transforms and accessors without data. Same contract as hostile_tests.cpp.
#include "gltf_builder.h"

namespace tavs::scene::test {
namespace {

// ---- asset header and required extensions --------------------------------------------------------

// A Draco-compressed primitive: its accessors have no bufferView, which tinygltf refuses before
// any extension check could run. The required extension must be the reason given.
TEST(SceneHostileSpec, DracoRequiredIsRefusedBeforeTheData) {
    GltfBuilder b;
    b.j["extensionsUsed"] = {"KHR_draco_mesh_compression"};
    b.j["extensionsRequired"] = {"KHR_draco_mesh_compression"};
    b.j["accessors"] = json::array({{{"componentType", 5123}, {"count", 6}, {"type", "SCALAR"}},
                                    {{"componentType", 5126}, {"count", 4}, {"type", "VEC3"}}});
    b.j["meshes"] =
        json::array({{{"primitives", json::array({{{"attributes", {{"POSITION", 1}}},
                                                   {"indices", 0},
                                                   {"extensions",
                                                    {{"KHR_draco_mesh_compression",
                                                      {{"bufferView", 0}, {"attributes", {{"POSITION", 0}}}}}}}}})}}});
    b.addNode({{"mesh", 0}});
    b.setScene({0});
    expectBadInput(b.write(testDir(), "draco.gltf"),
                   {"extensionsRequired[0]", "extension 'KHR_draco_mesh_compression' is required but not supported"});
}

TEST(SceneHostileSpec, Version1IsRefused) {
    GltfBuilder b = quadScene();
    b.j["asset"]["version"] = "1.0";
    expectBadInput(b.write(testDir(), "v1.gltf"), {"asset.version", "glTF 1.0 is not supported"});
}

TEST(SceneHostileSpec, Version3IsRefused) {
    GltfBuilder b = quadScene();
    b.j["asset"]["version"] = "3.0";
    expectBadInput(b.write(testDir(), "v3.gltf"), {"asset.version", "glTF 3.0 is not supported"});
}

TEST(SceneHostileSpec, VersionNotANumberIsRefused) {
    GltfBuilder b = quadScene();
    b.j["asset"]["version"] = "banana";
    expectBadInput(b.write(testDir(), "banana.gltf"), {"asset.version", "'banana' is not a glTF version"});
}

TEST(SceneHostileSpec, MinVersion3IsRefused) {
    GltfBuilder b = quadScene();
    b.j["asset"]["version"] = "3.0";
    b.j["asset"]["minVersion"] = "3.0";
    expectBadInput(b.write(testDir(), "min3.gltf"), {"asset.version", "3.0"});
    b.j["asset"]["version"] = "2.0";
    expectBadInput(b.write(testDir(), "min3b.gltf"), {"asset.minVersion", "3.0 is greater than asset.version"});
}

TEST(SceneHostileSpec, MinVersionNewerThan20IsRefused) {
    GltfBuilder b = quadScene();
    b.j["asset"]["version"] = "2.1";
    b.j["asset"]["minVersion"] = "2.1";
    expectBadInput(b.write(testDir(), "min21.gltf"), {"asset.minVersion", "requires glTF 2.1"});
}

TEST(SceneHostileSpec, MinorVersionsOf2AreAccepted) {
    GltfBuilder b = quadScene();
    b.j["asset"]["version"] = "2.1";
    b.j["asset"]["minVersion"] = "2.0";
    EXPECT_EQ(loadScene(b.write(testDir(), "v21.gltf")).meshes.size(), 1u);
}

// ---- accessor alignment (spec 3.6.2.4) -----------------------------------------------------------

TEST(SceneHostileSpec, AccessorByteOffsetMisaligned) {
    GltfBuilder b = quadScene();
    b.j["accessors"][0]["byteOffset"] = 2;  // float positions at offset 2
    expectBadInput(b.write(testDir(), "mis.gltf"),
                   {"accessors[0]", "byteOffset 2 is not a multiple of the component size (4 bytes)"});
}

TEST(SceneHostileSpec, ViewPlusAccessorOffsetMisaligned) {
    GltfBuilder b = quadScene();
    // The view starts 2 bytes into the buffer: each offset alone is even, the sum is not 4-aligned.
    b.bin.insert(b.bin.begin(), {0, 0, 0, 0});
    b.j["bufferViews"][0]["byteOffset"] = 2;
    b.j["bufferViews"][1]["byteOffset"] = b.j["bufferViews"][1]["byteOffset"].get<int>() + 4;
    expectBadInput(b.write(testDir(), "mis2.gltf"),
                   {"accessors[0]", "bufferViews[0].byteOffset 2 + byteOffset 0 is not a multiple"});
}

TEST(SceneHostileSpec, IndexOffsetMisalignedForU16) {
    GltfBuilder b = quadScene();
    b.j["accessors"][1]["byteOffset"] = 1;
    b.j["accessors"][1]["count"] = 3;
    expectBadInput(b.write(testDir(), "mis3.gltf"), {"accessors[1]", "component size (2 bytes)"});
}

TEST(SceneHostileSpec, StrideNotAMultipleOfFour) {
    GltfBuilder b = quadScene();
    b.j["bufferViews"][0]["byteStride"] = 14;
    expectBadInput(b.write(testDir(), "stride.gltf"), {"bufferViews[0].byteStride", "multiple of 4"});
}

// ---- properties tavs does not render ---------------------------------------------------------------

TEST(SceneHostileSpec, TextureSamplerOutOfRange) {
    GltfBuilder b = quadScene();
    b.j["samplers"] = json::array({json::object()});
    b.j["textures"] = json::array({{{"sampler", 3}}});
    expectBadInput(b.write(testDir(), "tex.gltf"), {"textures[0].sampler", "index 3 out of range"});
}

TEST(SceneHostileSpec, TextureSourceOutOfRange) {
    GltfBuilder b = quadScene();
    b.j["textures"] = json::array({{{"source", 0}}});
    expectBadInput(b.write(testDir(), "texsrc.gltf"), {"textures[0].source", "out of range"});
}

TEST(SceneHostileSpec, ImageBufferViewOutOfRange) {
    GltfBuilder b = quadScene();
    b.j["images"] = json::array({{{"bufferView", 9}, {"mimeType", "image/png"}}});
    expectBadInput(b.write(testDir(), "img.gltf"), {"images[0].bufferView", "out of range"});
}

// A texture reference rendering does not need: the file loads, with a warning (warning_tests.cpp).
TEST(SceneHostileSpec, MaterialTextureOutOfRangeIsAWarning) {
    GltfBuilder b = quadScene();
    b.j["materials"] = json::array({{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}});
    const Scene s = loadScene(b.write(testDir(), "mattex.gltf"));
    ASSERT_EQ(s.warnings.size(), 1u);
    EXPECT_EQ(s.warnings[0].element, "materials[0].pbrMetallicRoughness.baseColorTexture.index");
}

TEST(SceneHostileSpec, MaterialTextureIndexNotAnInteger) {
    GltfBuilder b = quadScene();
    b.j["materials"] = json::array({{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", "zero"}}}}}}});
    expectBadInput(b.write(testDir(), "mattex.gltf"),
                   {"materials[0].pbrMetallicRoughness.baseColorTexture.index", "expected a 32-bit integer"});
}

TEST(SceneHostileSpec, SkinInverseBindMatricesOutOfRange) {
    GltfBuilder b = quadScene();
    b.j["skins"] = json::array({{{"joints", {0}}, {"inverseBindMatrices", 7}}});
    expectBadInput(b.write(testDir(), "skin.gltf"), {"skins[0].inverseBindMatrices", "out of range"});
}

TEST(SceneHostileSpec, NumericAccessorNameIsAWarning) {
    GltfBuilder b = quadScene();
    b.j["accessors"][0]["name"] = 5;
    const Scene s = loadScene(b.write(testDir(), "name.gltf"));
    ASSERT_EQ(s.warnings.size(), 1u);
    EXPECT_EQ(s.warnings[0].element, "accessors[0].name");
}

TEST(SceneHostileSpec, BogusBufferViewTarget) {
    GltfBuilder b = quadScene();
    b.j["bufferViews"][0]["target"] = 12345;
    expectBadInput(b.write(testDir(), "target.gltf"), {"bufferViews[0].target", "12345 is neither 34962"});
}

TEST(SceneHostileSpec, CameraAspectRatioZero) {
    GltfBuilder b = quadScene();
    b.j["cameras"] =
        json::array({{{"type", "perspective"}, {"perspective", {{"yfov", 0.7}, {"aspectRatio", 0}, {"znear", 0.1}}}}});
    b.addNode({{"camera", 0}, {"translation", {0, 0, 5}}});
    b.setScene({0, 1});
    expectBadInput(b.write(testDir(), "aspect.gltf"), {"cameras[0].perspective.aspectRatio", "must be positive"});
}

TEST(SceneHostileSpec, CameraZfarZero) {
    GltfBuilder b = quadScene();
    b.j["cameras"] =
        json::array({{{"type", "perspective"}, {"perspective", {{"yfov", 0.7}, {"zfar", 0}, {"znear", 0.1}}}}});
    expectBadInput(b.write(testDir(), "zfar.gltf"), {"cameras[0].perspective.zfar", "must be positive"});
}

// ---- absurd transforms ----------------------------------------------------------------------------

TEST(SceneHostileSpec, HugeTranslation) {
    GltfBuilder b = quadScene();
    b.j["nodes"][0]["translation"] = {0, 2e15, 0};
    expectBadInput(b.write(testDir(), "bigt.gltf"), {"nodes[0].translation", "entry 1 is 2e+15"});
}

TEST(SceneHostileSpec, HugeMatrixEntry) {
    GltfBuilder b = quadScene();
    b.j["nodes"][0]["matrix"] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, -3e16, 0, 0, 0, 0, 1};
    expectBadInput(b.write(testDir(), "bigm.gltf"), {"nodes[0].matrix", "entry 10", "beyond the 1e+15"});
}

TEST(SceneHostileSpec, HugeScale) {
    GltfBuilder b = quadScene();
    b.j["nodes"][0]["scale"] = {1e16, 1, 1};
    expectBadInput(b.write(testDir(), "bigs.gltf"), {"nodes[0].scale", "entry 0"});
}

TEST(SceneHostileSpec, LargeButSaneTransformIsAccepted) {
    GltfBuilder b = quadScene();
    b.j["nodes"][0]["translation"] = {1e6, 0, 0};
    EXPECT_EQ(loadScene(b.write(testDir(), "ok.gltf")).nodes.size(), 1u);
}

GltfBuilder withCameraMatrix(const std::vector<double>& matrix) {
    GltfBuilder b = quadScene();
    b.j["cameras"] = json::array({{{"type", "perspective"}, {"perspective", {{"yfov", 0.7}, {"znear", 0.1}}}}});
    b.addNode({{"camera", 0}, {"matrix", matrix}});
    b.setScene({0, 1});
    return b;
}

TEST(SceneHostileSpec, CameraZeroScaleNotInvertible) {
    GltfBuilder b = quadScene();
    b.j["cameras"] = json::array({{{"type", "perspective"}, {"perspective", {{"yfov", 0.7}, {"znear", 0.1}}}}});
    b.addNode({{"camera", 0}, {"translation", {0, 0, 5}}, {"scale", {1, 0, 1}}});
    b.setScene({0, 1});
    expectBadInput(b.write(testDir(), "cam0.gltf"), {"nodes[1]", "camera world matrix is not invertible"});
}

TEST(SceneHostileSpec, CameraParallelColumnsNotInvertible) {
    // Every column has length 1, but X and Y are the same axis: a plane, not a frame.
    GltfBuilder b = withCameraMatrix({1, 0, 0, 0, 1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 5, 1});
    expectBadInput(b.write(testDir(), "camp.gltf"), {"nodes[1]", "camera world matrix is not invertible"});
}

TEST(SceneHostileSpec, LightZeroScaleNotInvertible) {
    GltfBuilder b = quadScene();
    b.j["extensionsUsed"] = {"KHR_lights_punctual"};
    b.j["extensions"]["KHR_lights_punctual"]["lights"] = json::array({{{"type", "directional"}}});
    b.addNode({{"scale", {0, 1, 1}}, {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
    b.setScene({0, 1});
    expectBadInput(b.write(testDir(), "light0.gltf"), {"nodes[1]", "light world matrix is not invertible"});
}

// ---- accessors without a bufferView (spec 3.6.2.3: all zeros) -------------------------------------

TEST(SceneHostileSpec, AccessorWithoutBufferViewReadsZeros) {
    GltfBuilder b = quadScene();
    // NORMAL without data: four zero normals, read as glTF defines (not garbage, not refused).
    b.j["accessors"].push_back({{"componentType", 5126}, {"count", 4}, {"type", "VEC3"}});
    b.j["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] = 2;
    const Scene s = loadScene(b.write(testDir(), "zeros.gltf"));
    ASSERT_EQ(s.meshes.size(), 1u);
    ASSERT_EQ(s.meshes[0].normals.size(), 4u);
    for (const glm::vec3& n : s.meshes[0].normals) EXPECT_EQ(n, glm::vec3(0.0f));
}

TEST(SceneHostileSpec, HugeAccessorWithoutBufferViewIsRefused) {
    GltfBuilder b = quadScene();
    b.j["accessors"].push_back({{"componentType", 5126}, {"count", 4000000000u}, {"type", "VEC3"}});
    b.j["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = 2;
    expectBadInput(b.write(testDir(), "hugezeros.gltf"),
                   {"accessors[2]", "count 4000000000 without a bufferView (all zeros) exceeds"});
}

TEST(SceneHostileSpec, IndicesWithoutBufferViewAreRefused) {
    GltfBuilder b = quadScene();
    b.j["accessors"][1].erase("bufferView");
    expectBadInput(b.write(testDir(), "noview.gltf"),
                   {"meshes[0].primitives[0].indices", "accessors[1] has no bufferView"});
}

TEST(SceneHostileSpec, SparseAccessorWithoutBufferViewIsRefused) {
    GltfBuilder b = quadScene();
    b.j["accessors"].push_back(
        {{"componentType", 5126},
         {"count", 4},
         {"type", "VEC3"},
         {"sparse",
          {{"count", 1}, {"indices", {{"bufferView", 1}, {"componentType", 5123}}}, {"values", {{"bufferView", 0}}}}}});
    b.j["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] = 2;
    expectBadInput(b.write(testDir(), "sparse.gltf"), {"accessors[2].sparse", "sparse accessors are not supported"});
}

}  // namespace
}  // namespace tavs::scene::test
