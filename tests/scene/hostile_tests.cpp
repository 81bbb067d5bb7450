// Hostile input: one test per case. Each must throw tavs::Error(BadInput) with a one-line message
// naming the file and the element (expectBadInput), and must not crash, hang or read out of bounds
// (the suite also runs under -fsanitize=address,undefined).
#include <limits>

#include "gltf_builder.h"

namespace tavs::scene::test {
namespace {

std::string writeText(const std::string& name, const std::string& text) {
    const std::string path = testDir() + "/" + name;
    writeBytes(path, text.data(), text.size());
    return path;
}

// ---- files and containers ----------------------------------------------------------------------

TEST(SceneHostile, MissingFile) { expectBadInput(testDir() + "/nope.gltf", {"not found"}); }

TEST(SceneHostile, EmptyFile) { expectBadInput(writeText("empty.gltf", ""), {"empty"}); }

TEST(SceneHostile, MalformedJson) {
    expectBadInput(writeText("bad.gltf", "{\"asset\": {\"version\": \"2.0\"},"), {"JSON"});
}

TEST(SceneHostile, JsonTopLevelNotObject) { expectBadInput(writeText("arr.gltf", "[1, 2, 3]"), {"JSON object"}); }

TEST(SceneHostile, MissingAsset) { expectBadInput(writeText("noasset.gltf", "{\"nodes\": []}"), {"asset"}); }

TEST(SceneHostile, DeeplyNestedExtras) {
    std::string text = "{\"asset\": {\"version\": \"2.0\"}, \"extras\": ";
    for (int i = 0; i < 100000; ++i) text += "[";
    for (int i = 0; i < 100000; ++i) text += "]";
    text += "}";
    expectBadInput(writeText("deep.gltf", text), {"nested"});
}

TEST(SceneHostile, TruncatedGlb) {
    const std::string dir = testDir();
    const std::string path = quadScene().write(dir, "t.glb", Container::Glb);
    std::vector<unsigned char> bytes = readBytes(path);
    bytes.resize(bytes.size() - 10);
    writeBytes(path, bytes.data(), bytes.size());
    expectBadInput(path, {"glb header", "declared length"});
}

TEST(SceneHostile, GlbShorterThanHeader) {
    const std::string path = testDir() + "/short.glb";
    writeBytes(path, "glTF\x02\0\0", 7);
    expectBadInput(path, {"glb header"});
}

TEST(SceneHostile, GlbBadMagic) {
    const std::string path = quadScene().write(testDir(), "m.glb", Container::Glb);
    std::vector<unsigned char> bytes = readBytes(path);
    bytes[0] = 'X';
    writeBytes(path, bytes.data(), bytes.size());
    expectBadInput(path, {"glb header", "magic"});
}

TEST(SceneHostile, GlbBadVersion) {
    const std::string path = quadScene().write(testDir(), "v.glb", Container::Glb);
    std::vector<unsigned char> bytes = readBytes(path);
    bytes[4] = 1;
    writeBytes(path, bytes.data(), bytes.size());
    expectBadInput(path, {"glb header", "version"});
}

TEST(SceneHostile, GlbJsonChunkLengthTooLarge) {
    const std::string path = quadScene().write(testDir(), "c.glb", Container::Glb);
    std::vector<unsigned char> bytes = readBytes(path);
    bytes[12] = 0xF0, bytes[13] = 0xFF, bytes[14] = 0xFF, bytes[15] = 0x7F;
    writeBytes(path, bytes.data(), bytes.size());
    expectBadInput(path, {"glb chunk 0", "exceeds"});
}

TEST(SceneHostile, GlbBinChunkLengthTooLarge) {
    const std::string path = quadScene().write(testDir(), "b.glb", Container::Glb);
    std::vector<unsigned char> bytes = readBytes(path);
    uint32_t jsonLength = 0;
    std::memcpy(&jsonLength, bytes.data() + 12, 4);
    const size_t binHeader = 20 + jsonLength;
    const uint32_t huge = 0xFFFFFFF0u;
    std::memcpy(bytes.data() + binHeader, &huge, 4);
    writeBytes(path, bytes.data(), bytes.size());
    expectBadInput(path, {"glb chunk 1", "exceeds"});
}

TEST(SceneHostile, GlbBufferLongerThanBinChunk) {
    GltfBuilder b = quadScene();
    b.finishBuffers(Container::Glb, "");
    b.j["buffers"][0]["byteLength"] = 4096;
    expectBadInput(b.write(testDir(), "short.glb", Container::Glb), {"buffers[0]", "BIN chunk"});
}

// ---- buffers, views, accessors -----------------------------------------------------------------

TEST(SceneHostile, MissingExternalBin) {
    GltfBuilder b = quadScene();
    b.finishBuffers(Container::ExternalBin, "missing.bin");
    expectBadInput(b.write(testDir(), "ext.gltf", Container::DataUri), {"buffers[0]", "missing.bin", "not found"});
}

TEST(SceneHostile, ExternalBinShorterThanDeclared) {
    const std::string dir = testDir();
    GltfBuilder b = quadScene();
    const std::string path = b.write(dir, "short.gltf", Container::ExternalBin);
    const std::vector<unsigned char> bin = readBytes(dir + "/short.gltf.bin");
    writeBytes(dir + "/short.gltf.bin", bin.data(), bin.size() / 2);
    expectBadInput(path, {"buffers[0]", "byteLength"});
}

TEST(SceneHostile, DataUriShorterThanDeclared) {
    GltfBuilder b = quadScene();
    b.finishBuffers(Container::DataUri, "");
    b.j["buffers"][0]["byteLength"] = b.bin.size() + 16;
    expectBadInput(b.write(testDir(), "uri.gltf"), {"buffers[0]", "data URI"});
}

TEST(SceneHostile, BufferWithoutUriInGltf) {
    GltfBuilder b = quadScene();
    b.j["buffers"] = json::array({{{"byteLength", b.bin.size()}}});
    expectBadInput(b.write(testDir(), "nouri.gltf"), {"buffers[0]", "uri"});
}

TEST(SceneHostile, BufferViewBeyondBuffer) {
    GltfBuilder b = quadScene();
    b.j["bufferViews"][1]["byteLength"] = 1000;
    expectBadInput(b.write(testDir(), "view.gltf"), {"bufferViews[1]", "exceeds buffers[0]"});
}

TEST(SceneHostile, BufferViewOffsetWraps) {
    GltfBuilder b = quadScene();
    b.j["bufferViews"][1]["byteOffset"] = std::numeric_limits<uint64_t>::max() - 2;
    expectBadInput(b.write(testDir(), "wrap.gltf"), {"bufferViews[1]"});
}

TEST(SceneHostile, AccessorHugeCount) {
    GltfBuilder b = quadScene();
    b.j["accessors"][0]["count"] = uint64_t(1) << 62;  // count * 12 wraps 2^64
    expectBadInput(b.write(testDir(), "count.gltf"), {"accessors[0]", "exceeds bufferViews[0]"});
}

TEST(SceneHostile, AccessorByteOffsetNear2Pow32) {
    GltfBuilder b = quadScene();
    b.j["accessors"][0]["byteOffset"] = 4294967292u;
    expectBadInput(b.write(testDir(), "off32.gltf"), {"accessors[0]", "exceeds bufferViews[0]"});
}

TEST(SceneHostile, AccessorByteOffsetWraps2Pow64) {
    GltfBuilder b = quadScene();
    b.j["accessors"][0]["byteOffset"] = std::numeric_limits<uint64_t>::max() - 3;
    expectBadInput(b.write(testDir(), "off64.gltf"), {"accessors[0]", "exceeds bufferViews[0]"});
}

TEST(SceneHostile, AccessorCountZero) {
    GltfBuilder b = quadScene();
    b.j["accessors"][0]["count"] = 0;
    expectBadInput(b.write(testDir(), "zero.gltf"), {"accessors[0].count"});
}

TEST(SceneHostile, StrideSmallerThanElement) {
    GltfBuilder b = quadScene();
    b.j["bufferViews"][0]["byteStride"] = 4;  // VEC3 float needs 12
    expectBadInput(b.write(testDir(), "stride.gltf"), {"bufferViews[0]", "byteStride 4", "accessors[0]"});
}

TEST(SceneHostile, StrideTooLarge) {
    GltfBuilder b = quadScene();
    b.j["bufferViews"][0]["byteStride"] = 256;
    expectBadInput(b.write(testDir(), "stride256.gltf"), {"bufferViews[0].byteStride"});
}

TEST(SceneHostile, SparseAccessorRejected) {
    GltfBuilder b = quadScene();
    b.j["accessors"][0]["sparse"] = {
        {"count", 1}, {"indices", {{"bufferView", 1}, {"componentType", 5123}}}, {"values", {{"bufferView", 0}}}};
    expectBadInput(b.write(testDir(), "sparse.gltf"), {"accessors[0].sparse", "not supported"});
}

TEST(SceneHostile, PositionWrongComponentType) {
    GltfBuilder b = quadScene();
    b.j["accessors"][0]["componentType"] = 5123;  // unsigned short VEC3
    b.j["accessors"][0]["count"] = 2;
    expectBadInput(b.write(testDir(), "posu16.gltf"), {"accessors[0]", "POSITION", "float VEC3"});
}

TEST(SceneHostile, PositionWrongType) {
    GltfBuilder b = quadScene();
    b.j["accessors"][0]["type"] = "VEC2";
    expectBadInput(b.write(testDir(), "posvec2.gltf"), {"accessors[0]", "POSITION"});
}

TEST(SceneHostile, MissingPosition) {
    GltfBuilder b = quadScene();
    b.j["meshes"][0]["primitives"][0]["attributes"] = {{"NORMAL", 0}};
    expectBadInput(b.write(testDir(), "nopos.gltf"), {"meshes[0].primitives[0]", "POSITION"});
}

TEST(SceneHostile, NormalCountMismatch) {
    GltfBuilder b = quadScene();
    const int n = b.addVec3({{0, 0, 1}, {0, 0, 1}});
    b.j["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] = n;
    expectBadInput(b.write(testDir(), "ncount.gltf"), {"NORMAL", "2 normals for 4 positions"});
}

TEST(SceneHostile, IndicesWrongType) {
    GltfBuilder b = quadScene();
    b.j["accessors"][1]["componentType"] = 5126;  // float indices
    b.j["accessors"][1]["count"] = 3;
    expectBadInput(b.write(testDir(), "fidx.gltf"), {"accessors[1]", "indices"});
}

TEST(SceneHostile, IndexOutOfRange) {
    GltfBuilder b;
    const int pos = b.addVec3({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}});
    const int idx = b.addIndices<uint16_t>({0, 1, 7});
    b.addMesh(pos, idx);
    b.addNode({{"mesh", 0}});
    b.setScene({0});
    expectBadInput(b.write(testDir(), "idx.gltf"), {"accessors[1]", "index 7", "3 vertices"});
}

TEST(SceneHostile, IndexCountNotMultipleOfThree) {
    GltfBuilder b = quadScene();
    b.j["accessors"][1]["count"] = 4;
    expectBadInput(b.write(testDir(), "idx4.gltf"), {"meshes[0].primitives[0]", "multiple of 3"});
}

TEST(SceneHostile, NaNPosition) {
    GltfBuilder b;
    const int pos = b.addVec3({{0, 0, 0}, {std::numeric_limits<float>::quiet_NaN(), 0, 0}, {1, 1, 0}});
    b.addMesh(pos);
    b.addNode({{"mesh", 0}});
    b.setScene({0});
    expectBadInput(b.write(testDir(), "nan.gltf"), {"accessors[0]", "POSITION", "element 1", "not finite"});
}

TEST(SceneHostile, InfNormal) {
    GltfBuilder b = quadScene();
    const float inf = std::numeric_limits<float>::infinity();
    const int n = b.addVec3({{0, 0, 1}, {0, 0, 1}, {0, inf, 1}, {0, 0, 1}});
    b.j["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] = n;
    expectBadInput(b.write(testDir(), "infn.gltf"), {"accessors[2]", "NORMAL", "not finite"});
}

// ---- nodes and the graph -----------------------------------------------------------------------

TEST(SceneHostile, OverflowingNumberInTranslation) {
    // JSON cannot spell Inf/NaN; 1e400 is the closest a file gets, and nlohmann refuses it at parse time.
    GltfBuilder b = quadScene();
    b.j["nodes"][0]["translation"] = {12345.5, 0, 0};
    b.finishBuffers(Container::DataUri, "");
    std::string text = b.j.dump();
    text.replace(text.find("12345.5"), 7, "1e400");
    expectBadInput(writeText("inft.gltf", text), {"JSON", "overflow"});
}

// Finite doubles beyond float range become Inf in the float scene model: the same hazard as Inf.
TEST(SceneHostile, TranslationBeyondFloatRange) {
    GltfBuilder b = quadScene();
    b.j["nodes"][0]["translation"] = {1e300, 0, 0};
    expectBadInput(b.write(testDir(), "bigt.gltf"), {"nodes[0].translation", "not finite"});
}

TEST(SceneHostile, ScaleBeyondFloatRange) {
    GltfBuilder b = quadScene();
    b.j["nodes"][0]["scale"] = {1, -1e39, 1};
    expectBadInput(b.write(testDir(), "bigs.gltf"), {"nodes[0].scale", "not finite"});
}

TEST(SceneHostile, RotationBeyondFloatRange) {
    GltfBuilder b = quadScene();
    b.j["nodes"][0]["rotation"] = {0, 0, 1e200, 1};
    expectBadInput(b.write(testDir(), "bigr.gltf"), {"nodes[0].rotation", "not finite"});
}

TEST(SceneHostile, ZeroRotationQuaternion) {
    GltfBuilder b = quadScene();
    b.j["nodes"][0]["rotation"] = {0, 0, 0, 0};
    expectBadInput(b.write(testDir(), "q0.gltf"), {"nodes[0].rotation", "unit quaternion"});
}

TEST(SceneHostile, MatrixBeyondFloatRange) {
    GltfBuilder b = quadScene();
    b.j["nodes"][0]["matrix"] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1e300, 0, 0, 1};
    expectBadInput(b.write(testDir(), "bigm.gltf"), {"nodes[0].matrix", "not finite"});
}

TEST(SceneHostile, MatrixTransformOverflowsBounds) {
    // Each matrix is within the accepted 1e15, but the product of the hierarchy overflows to Inf.
    GltfBuilder b = quadScene();
    const json big = {1e14, 0, 0, 0, 0, 1e14, 0, 0, 0, 0, 1e14, 0, 0, 0, 0, 1};
    b.j["nodes"][0]["matrix"] = big;
    b.j["nodes"][0]["children"] = {1};
    b.addNode({{"matrix", big}, {"children", {2}}});
    b.addNode({{"matrix", big}, {"mesh", 0}});
    expectBadInput(b.write(testDir(), "overflow.gltf"), {"scene bounds", "not finite"});
}

TEST(SceneHostile, MatrixWrongLength) {
    GltfBuilder b = quadScene();
    b.j["nodes"][0]["matrix"] = {1, 0, 0, 0};
    expectBadInput(b.write(testDir(), "m4.gltf"), {"nodes[0].matrix", "16 numbers"});
}

TEST(SceneHostile, MatrixAndTrsTogether) {
    GltfBuilder b = quadScene();
    b.j["nodes"][0]["matrix"] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    b.j["nodes"][0]["translation"] = {1, 0, 0};
    expectBadInput(b.write(testDir(), "mtrs.gltf"), {"nodes[0]", "both matrix"});
}

TEST(SceneHostile, NodeCycle) {
    GltfBuilder b = quadScene();
    b.j["nodes"] = json::array({{{"mesh", 0}}, {{"children", {2}}}, {{"children", {3}}}, {{"children", {1}}}});
    expectBadInput(b.write(testDir(), "cycle.gltf"), {"nodes[", "cycle"});
}

TEST(SceneHostile, NodeIsItsOwnChild) {
    GltfBuilder b = quadScene();
    b.j["nodes"][0]["children"] = {0};
    expectBadInput(b.write(testDir(), "self.gltf"), {"nodes[0].children[0]", "own child"});
}

TEST(SceneHostile, NodeWithTwoParents) {
    GltfBuilder b = quadScene();
    b.j["nodes"] = json::array({{{"children", {2}}}, {{"children", {2}}}, {{"mesh", 0}}});
    b.setScene({0, 1});
    expectBadInput(b.write(testDir(), "twoparents.gltf"), {"nodes[1].children[0]", "two parents"});
}

TEST(SceneHostile, ChildIndexOutOfRange) {
    GltfBuilder b = quadScene();
    b.j["nodes"][0]["children"] = {9};
    expectBadInput(b.write(testDir(), "child.gltf"), {"nodes[0].children[0]", "out of range"});
}

TEST(SceneHostile, SceneNodeIndexOutOfRange) {
    GltfBuilder b = quadScene();
    b.setScene({0, 4});
    expectBadInput(b.write(testDir(), "scenenode.gltf"), {"scenes[0].nodes[1]", "out of range"});
}

TEST(SceneHostile, SceneNodeNotARoot) {
    GltfBuilder b = quadScene();
    b.j["nodes"][0]["children"] = {1};
    b.addNode(json::object());
    b.setScene({0, 1});
    expectBadInput(b.write(testDir(), "notroot.gltf"), {"scenes[0].nodes[1]", "not a root"});
}

TEST(SceneHostile, SceneIndexOutOfRange) {
    GltfBuilder b = quadScene();
    b.j["scene"] = 3;
    expectBadInput(b.write(testDir(), "scene.gltf"), {"scene", "out of range"});
}

TEST(SceneHostile, MeshIndexOutOfRange) {
    GltfBuilder b = quadScene();
    b.j["nodes"][0]["mesh"] = 5;
    expectBadInput(b.write(testDir(), "mesh.gltf"), {"nodes[0].mesh", "out of range"});
}

TEST(SceneHostile, NegativeMeshIndex) {
    GltfBuilder b = quadScene();
    b.j["nodes"][0]["mesh"] = -1;
    expectBadInput(b.write(testDir(), "negmesh.gltf"), {"nodes[0].mesh", "negative"});
}

TEST(SceneHostile, CameraIndexOutOfRange) {
    GltfBuilder b = quadScene();
    b.j["nodes"][0]["camera"] = 0;
    expectBadInput(b.write(testDir(), "cam.gltf"), {"nodes[0].camera", "out of range"});
}

TEST(SceneHostile, LightIndexOutOfRange) {
    GltfBuilder b = quadScene();
    b.j["extensions"]["KHR_lights_punctual"]["lights"] = json::array({{{"type", "spot"}}});
    b.j["nodes"][0]["extensions"]["KHR_lights_punctual"]["light"] = 2;
    expectBadInput(b.write(testDir(), "light.gltf"), {"nodes[0].extensions.KHR_lights_punctual.light", "out of range"});
}

TEST(SceneHostile, AccessorIndexOutOfRange) {
    GltfBuilder b = quadScene();
    b.j["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = 17;
    expectBadInput(b.write(testDir(), "acc.gltf"), {"meshes[0].primitives[0].attributes.POSITION", "out of range"});
}

TEST(SceneHostile, BufferIndexOutOfRange) {
    GltfBuilder b = quadScene();
    b.j["bufferViews"][0]["buffer"] = 1;
    expectBadInput(b.write(testDir(), "buf.gltf"), {"bufferViews[0].buffer", "out of range"});
}

// ---- meshes -----------------------------------------------------------------------------------

TEST(SceneHostile, MeshWithZeroPrimitives) {
    GltfBuilder b = quadScene();
    b.j["meshes"][0]["primitives"] = json::array();
    expectBadInput(b.write(testDir(), "noprims.gltf"), {"meshes[0].primitives", "no primitives"});
}

TEST(SceneHostile, LinePrimitive) {
    GltfBuilder b = quadScene();
    b.j["meshes"][0]["primitives"][0]["mode"] = 1;
    expectBadInput(b.write(testDir(), "lines.gltf"), {"meshes[0].primitives[0]", "mode 1", "lines"});
}

TEST(SceneHostile, PointPrimitive) {
    GltfBuilder b = quadScene();
    b.j["meshes"][0]["primitives"][0]["mode"] = 0;
    expectBadInput(b.write(testDir(), "points.gltf"), {"meshes[0].primitives[0]", "points"});
}

// ---- extensions, JSON types -------------------------------------------------------------------

TEST(SceneHostile, UnsupportedRequiredExtension) {
    GltfBuilder b = quadScene();
    b.j["extensionsRequired"] = {"KHR_lights_punctual", "KHR_draco_mesh_compression"};
    expectBadInput(b.write(testDir(), "ext.gltf"), {"extensionsRequired[1]", "KHR_draco_mesh_compression"});
}

TEST(SceneHostile, NodesIsANumber) {
    GltfBuilder b = quadScene();
    b.j["nodes"] = 5;
    b.j.erase("scenes");
    b.j.erase("scene");
    expectBadInput(b.write(testDir(), "nodes5.gltf"), {"nodes", "expected an array"});
}

TEST(SceneHostile, TranslationIsAString) {
    GltfBuilder b = quadScene();
    b.j["nodes"][0]["translation"] = "x";
    expectBadInput(b.write(testDir(), "tstr.gltf"), {"nodes[0].translation", "expected an array"});
}

TEST(SceneHostile, TranslationElementIsAString) {
    GltfBuilder b = quadScene();
    b.j["nodes"][0]["translation"] = {1, "y", 3};
    expectBadInput(b.write(testDir(), "telem.gltf"), {"nodes[0].translation[1]", "expected a number"});
}

TEST(SceneHostile, CountIsAString) {
    GltfBuilder b = quadScene();
    b.j["accessors"][0]["count"] = "4";
    expectBadInput(b.write(testDir(), "countstr.gltf"), {"accessors[0].count", "non-negative integer"});
}

TEST(SceneHostile, IndexIsAFraction) {
    GltfBuilder b = quadScene();
    b.j["nodes"][0]["mesh"] = 0.5;
    expectBadInput(b.write(testDir(), "frac.gltf"), {"nodes[0].mesh", "integer"});
}

TEST(SceneHostile, NodeIsNotAnObject) {
    GltfBuilder b = quadScene();
    b.j["nodes"].push_back(7);
    expectBadInput(b.write(testDir(), "node7.gltf"), {"nodes[1]", "expected an object"});
}

TEST(SceneHostile, BaseColorOutOfRange) {
    GltfBuilder b = quadScene();
    b.j["materials"] = json::array({{{"pbrMetallicRoughness", {{"baseColorFactor", {1, 1, 1e300, 1}}}}}});
    expectBadInput(b.write(testDir(), "color.gltf"), {"materials[0].pbrMetallicRoughness.baseColorFactor"});
}

// ---- camera, lights, medium ---------------------------------------------------------------------

TEST(SceneHostile, OrthographicCamera) {
    GltfBuilder b = quadScene();
    b.j["cameras"] = json::array(
        {{{"type", "orthographic"}, {"orthographic", {{"xmag", 1}, {"ymag", 1}, {"znear", 0.1}, {"zfar", 10}}}}});
    b.j["nodes"][0]["camera"] = 0;
    expectBadInput(b.write(testDir(), "ortho.gltf"), {"cameras[0]", "orthographic", "not supported"});
}

TEST(SceneHostile, CameraBadFov) {
    GltfBuilder b = quadScene();
    b.j["cameras"] = json::array({{{"type", "perspective"}, {"perspective", {{"yfov", -1}, {"znear", 0.1}}}}});
    b.j["nodes"][0]["camera"] = 0;
    expectBadInput(b.write(testDir(), "fov.gltf"), {"cameras[0].perspective.yfov"});
}

TEST(SceneHostile, SpotConeInnerNotBelowOuter) {
    GltfBuilder b = quadScene();
    b.j["extensions"]["KHR_lights_punctual"]["lights"] =
        json::array({{{"type", "spot"}, {"spot", {{"innerConeAngle", 0.5}, {"outerConeAngle", 0.5}}}}});
    b.j["nodes"][0]["extensions"]["KHR_lights_punctual"]["light"] = 0;
    expectBadInput(b.write(testDir(), "cone.gltf"), {"KHR_lights_punctual.lights[0].spot", "inner"});
}

TEST(SceneHostile, SpotConeBeyondHalfPi) {
    GltfBuilder b = quadScene();
    b.j["extensions"]["KHR_lights_punctual"]["lights"] =
        json::array({{{"type", "spot"}, {"spot", {{"outerConeAngle", 2.0}}}}});
    expectBadInput(b.write(testDir(), "cone2.gltf"), {"KHR_lights_punctual.lights[0].spot", "pi/2"});
}

TEST(SceneHostile, LightIntensityIsAString) {
    GltfBuilder b = quadScene();
    b.j["extensions"]["KHR_lights_punctual"]["lights"] = json::array({{{"type", "spot"}, {"intensity", "bright"}}});
    expectBadInput(b.write(testDir(), "lint.gltf"), {"KHR_lights_punctual.lights[0].intensity", "number"});
}

TEST(SceneHostile, MediumSigmaIsAString) {
    GltfBuilder b = quadScene();
    b.j["scenes"][0]["extras"] = {{"tavs", {{"medium", {{"sigma_a", "x"}}}}}};
    expectBadInput(b.write(testDir(), "med1.gltf"), {"scenes[0].extras.tavs.medium.sigma_a", "expected a number"});
}

TEST(SceneHostile, MediumSigmaWrongArrayLength) {
    GltfBuilder b = quadScene();
    b.j["scenes"][0]["extras"] = {{"tavs", {{"medium", {{"sigma_s", {0.1, 0.2}}}}}}};
    expectBadInput(b.write(testDir(), "med2.gltf"), {"scenes[0].extras.tavs.medium.sigma_s", "array of 2"});
}

TEST(SceneHostile, MediumNegativeSigma) {
    GltfBuilder b = quadScene();
    b.j["scenes"][0]["extras"] = {{"tavs", {{"medium", {{"sigma_s", {0.1, -0.2, 0.1}}}}}}};
    expectBadInput(b.write(testDir(), "med3.gltf"), {"sigma_s", "non-negative"});
}

TEST(SceneHostile, MediumGOutOfRange) {
    GltfBuilder b = quadScene();
    b.j["scenes"][0]["extras"] = {{"tavs", {{"medium", {{"g", 1.0}}}}}};
    expectBadInput(b.write(testDir(), "med4.gltf"), {"scenes[0].extras.tavs.medium.g", "(-1, 1)"});
}

TEST(SceneHostile, MediumGIsABool) {
    GltfBuilder b = quadScene();
    b.j["scenes"][0]["extras"] = {{"tavs", {{"medium", {{"g", true}}}}}};
    expectBadInput(b.write(testDir(), "med5.gltf"), {"scenes[0].extras.tavs.medium.g", "expected a number"});
}

TEST(SceneHostile, MediumIsNotAnObject) {
    GltfBuilder b = quadScene();
    b.j["scenes"][0]["extras"] = {{"tavs", {{"medium", 3}}}};
    expectBadInput(b.write(testDir(), "med6.gltf"), {"scenes[0].extras.tavs.medium", "expected an object"});
}

// ---- animations --------------------------------------------------------------------------------

GltfBuilder withAnimation(const std::vector<float>& times, const std::vector<glm::vec3>& values,
                          const char* interpolation = "LINEAR") {
    GltfBuilder b = quadScene();
    const int in = b.addScalars(times);
    const int out = b.addVec3(values);
    b.j["animations"] = json::array(
        {{{"samplers", json::array({{{"input", in}, {"output", out}, {"interpolation", interpolation}}})},
          {"channels", json::array({{{"sampler", 0}, {"target", {{"node", 0}, {"path", "translation"}}}}})}}});
    return b;
}

TEST(SceneHostile, AnimationTimesNotIncreasing) {
    GltfBuilder b = withAnimation({0, 1, 1}, {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}});
    expectBadInput(b.write(testDir(), "times.gltf"), {"animations[0].samplers[0].input", "strictly increasing"});
}

TEST(SceneHostile, AnimationTimeNaN) {
    GltfBuilder b = withAnimation({0, std::numeric_limits<float>::quiet_NaN()}, {{0, 0, 0}, {1, 0, 0}});
    expectBadInput(b.write(testDir(), "tnan.gltf"), {"animations[0].samplers[0].input", "not finite"});
}

TEST(SceneHostile, AnimationOutputNaN) {
    GltfBuilder b = withAnimation({0, 1}, {{0, 0, 0}, {1, std::numeric_limits<float>::quiet_NaN(), 0}});
    expectBadInput(b.write(testDir(), "onan.gltf"), {"animations[0].samplers[0].output", "not finite"});
}

TEST(SceneHostile, AnimationCountMismatch) {
    GltfBuilder b = withAnimation({0, 1, 2}, {{0, 0, 0}, {1, 0, 0}});
    expectBadInput(b.write(testDir(), "count.gltf"), {"animations[0].samplers[0]", "2 output values for 3 keys"});
}

TEST(SceneHostile, CubicSplineNeedsThreeOutputsPerKey) {
    GltfBuilder b = withAnimation({0, 1}, {{0, 0, 0}, {1, 0, 0}}, "CUBICSPLINE");
    expectBadInput(b.write(testDir(), "cubic.gltf"), {"animations[0].samplers[0]", "expects 6"});
}

TEST(SceneHostile, AnimationUnknownInterpolation) {
    GltfBuilder b = withAnimation({0, 1}, {{0, 0, 0}, {1, 0, 0}}, "SMOOTH");
    expectBadInput(b.write(testDir(), "interp.gltf"), {"animations[0].samplers[0].interpolation", "SMOOTH"});
}

TEST(SceneHostile, AnimationTargetsMatrixNode) {
    GltfBuilder b = withAnimation({0, 1}, {{0, 0, 0}, {1, 0, 0}});
    b.j["nodes"][0]["matrix"] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    expectBadInput(b.write(testDir(), "animmat.gltf"), {"animations[0].channels[0]", "matrix"});
}

TEST(SceneHostile, AnimationRotationOutputWrongType) {
    GltfBuilder b = withAnimation({0, 1}, {{0, 0, 0}, {1, 0, 0}});
    b.j["animations"][0]["channels"][0]["target"]["path"] = "rotation";  // VEC3 output for a rotation
    expectBadInput(b.write(testDir(), "rotvec3.gltf"), {"animations[0].samplers[0].output", "float VEC4"});
}

TEST(SceneHostile, AnimationSamplerIndexOutOfRange) {
    GltfBuilder b = withAnimation({0, 1}, {{0, 0, 0}, {1, 0, 0}});
    b.j["animations"][0]["channels"][0]["sampler"] = 3;
    expectBadInput(b.write(testDir(), "samp.gltf"), {"animations[0].channels[0].sampler", "out of range"});
}

// A problem only tinygltf checks (a skin without its required "joints"; tinygltf 2.7 fails without
// an error text here): still BadInput, one line, prefixed with the file name.
TEST(SceneHostile, SkinWithoutJointsNamesTheSkin) {
    GltfBuilder b = quadScene();
    b.j["skins"] = json::array({json::object()});
    expectBadInput(b.write(testDir(), "skin.gltf"), {"skins[0].joints", "required"});
}

// ---- corruption sweeps ------------------------------------------------------------------------

// Every proper prefix of a valid GLB is a truncated file: all must be refused cleanly.
TEST(SceneHostile, EveryTruncationOfAGlbIsRefused) {
    const std::string dir = testDir();
    const std::vector<unsigned char> full = readBytes(quadScene().write(dir, "full.glb", Container::Glb));
    ASSERT_GT(full.size(), 100u);
    const std::string path = dir + "/cut.glb";
    for (size_t n = 0; n < full.size(); ++n) {
        writeBytes(path, full.data(), n);
        SCOPED_TRACE("prefix of " + std::to_string(n) + " bytes");
        expectBadInput(path, {});
    }
}

// Random byte corruption (fixed seed): loading either succeeds or throws BadInput; never crashes,
// hangs or throws anything else. Under ASan/UBSan this is the out-of-bounds proof for the binary path.
TEST(SceneHostile, RandomByteCorruptionIsSafe) {
    const std::string dir = testDir();
    GltfBuilder b = quadScene();
    const int in = b.addScalars({0, 1});
    const int out = b.addVec3({{0, 0, 0}, {1, 0, 0}});
    b.j["animations"] = json::array(
        {{{"samplers", json::array({{{"input", in}, {"output", out}}})},
          {"channels", json::array({{{"sampler", 0}, {"target", {{"node", 0}, {"path", "translation"}}}}})}}});
    const std::vector<unsigned char> original = readBytes(b.write(dir, "orig.glb", Container::Glb));
    const std::string path = dir + "/fuzz.glb";
    uint64_t state = 0x9E3779B97F4A7C15ull;
    auto next = [&] {
        state = state * 6364136223846793005ull + 1442695040888963407ull;
        return static_cast<uint32_t>(state >> 33);
    };
    int refused = 0, loaded = 0;
    for (int iter = 0; iter < 400; ++iter) {
        std::vector<unsigned char> bytes = original;
        const int flips = 1 + static_cast<int>(next() % 4);
        for (int f = 0; f < flips; ++f) bytes[next() % bytes.size()] = static_cast<unsigned char>(next());
        writeBytes(path, bytes.data(), bytes.size());
        try {
            (void)loadScene(path);
            ++loaded;
        } catch (const tavs::Error& e) {
            EXPECT_EQ(e.kind(), tavs::ErrorKind::BadInput);
            EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
            ++refused;
        } catch (const std::exception& e) {
            ADD_FAILURE() << "iteration " << iter << ": non-tavs exception: " << e.what();
        }
    }
    EXPECT_GT(refused, 0);
    EXPECT_EQ(refused + loaded, 400);
}

}  // namespace
}  // namespace tavs::scene::test
